# Generated site 177 (seed 0): estuary harbour, coast facing 112 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-177
description: 'Generated site 177 (seed 0): estuary harbour, coast facing 112 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 116.9118899, lat_deg: 18.0492786}
land_file: gen-s0-177_land.geojson
domain: {lon_min_deg: 116.9011877, lat_min_deg: 18.0404589, lon_max_deg: 116.9225931, lat_max_deg: 18.0580978}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 201.6
    points:
    - [116.9119213, 18.0540051]
    - [116.870112, 18.0698107]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 116.9096539, lat_deg: 18.0526109, height_m: 15.6, yaw_deg: 109.3, pitch_deg: 8.0,
  fx_px: 470.4, fy_px: 470.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 116.9089317, lat_deg: 18.0496212, height_m: 28.4, yaw_deg: 134.2, pitch_deg: 5.0,
  fx_px: 559.5, fy_px: 559.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 116.9071401, lat_deg: 18.0460646, height_m: 28.5, yaw_deg: 133.4, pitch_deg: 6.3,
  fx_px: 611.9, fy_px: 611.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 116.9085217, lat_deg: 18.0487048, height_m: 12.5, yaw_deg: 106.6, pitch_deg: 4.3,
  fx_px: 1734.4, fy_px: 1734.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 116.9084933, lat_deg: 18.0485506, height_m: 12.8, yaw_deg: 87.4, pitch_deg: 2.4,
  fx_px: 1567.8, fy_px: 1567.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 116.9075378, lat_deg: 18.047543, height_m: 27.6, yaw_deg: 80.0, pitch_deg: 6.7,
  fx_px: 2454.0, fy_px: 2454.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 116.9112796, lat_deg: 18.0530177, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: 116.912159, lat_deg: 18.0551453, height_m: 5.8}
