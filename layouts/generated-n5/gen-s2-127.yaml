# Generated site 127 (seed 2): estuary harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-127
description: 'Generated site 127 (seed 2): estuary harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 160.6927771, lat_deg: 10.6388147}
land_file: gen-s2-127_land.geojson
domain: {lon_min_deg: 160.6826423, lat_min_deg: 10.6312734, lon_max_deg: 160.7029124, lat_max_deg: 10.6463557}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.4
    points:
    - [160.6939165, 10.6387952]
    - [160.6923349, 10.681414]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 160.6925328, lat_deg: 10.6412287, height_m: 8.9, yaw_deg: 162.8, pitch_deg: 6.9,
  fx_px: 655.7, fy_px: 655.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 160.6923598, lat_deg: 10.6411903, height_m: 34.5, yaw_deg: 192.1, pitch_deg: 3.2,
  fx_px: 2193.5, fy_px: 2193.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 160.6962292, lat_deg: 10.6410595, height_m: 9.6, yaw_deg: 160.3, pitch_deg: 7.9,
  fx_px: 2121.2, fy_px: 2121.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 160.6925897, lat_deg: 10.6426506, height_m: 5.2}
- {type: lidar, name: lidar_2, lon_deg: 160.6970117, lat_deg: 10.6412906, height_m: 7.6}
