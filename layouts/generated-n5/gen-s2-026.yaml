# Generated site 26 (seed 2): estuary harbour, coast facing 340 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-026
description: 'Generated site 26 (seed 2): estuary harbour, coast facing 340 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -19.7844846, lat_deg: -0.6739943}
land_file: gen-s2-026_land.geojson
domain: {lon_min_deg: -19.7946362, lat_min_deg: -0.6811895, lon_max_deg: -19.774333, lat_max_deg: -0.6667991}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 153.7
    points:
    - [-19.7855575, -0.6754087]
    - [-19.7705956, -0.7163538]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -19.7853414, lat_deg: -0.6784494, height_m: 29.7, yaw_deg: 10.9, pitch_deg: 4.5,
  fx_px: 524.0, fy_px: 524.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -19.7871738, lat_deg: -0.6785996, height_m: 12.9, yaw_deg: 329.5, pitch_deg: 7.0,
  fx_px: 1820.2, fy_px: 1820.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -19.7784911, lat_deg: -0.6758339, height_m: 34.2, yaw_deg: 5.3, pitch_deg: 2.6,
  fx_px: 2200.7, fy_px: 2200.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -19.7848089, lat_deg: -0.6753532, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -19.7861634, lat_deg: -0.6758547, height_m: 5.3}
