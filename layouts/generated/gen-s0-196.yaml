# Generated site 196 (seed 0): basin harbour, coast facing 137 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-196
description: 'Generated site 196 (seed 0): basin harbour, coast facing 137 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -16.6958442, lat_deg: -46.0880587}
land_file: gen-s0-196_land.geojson
domain: {lon_min_deg: -16.7081808, lat_min_deg: -46.0977761, lon_max_deg: -16.683512, lat_max_deg: -46.07834}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 274.3
    points:
    - [-16.6925634, -46.0851062]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -16.705845, lat_deg: -46.0911972, height_m: 9.6, yaw_deg: 150.4, pitch_deg: 7.8,
  fx_px: 2347.6, fy_px: 2347.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -16.6946164, lat_deg: -46.0842586, height_m: 32.6, yaw_deg: 150.6, pitch_deg: 2.7,
  fx_px: 1232.5, fy_px: 1232.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -16.7056557, lat_deg: -46.0910599, height_m: 27.1, yaw_deg: 156.9, pitch_deg: 1.5,
  fx_px: 1285.7, fy_px: 1285.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -16.705857, lat_deg: -46.0912117, height_m: 16.4, yaw_deg: 118.2, pitch_deg: 5.5,
  fx_px: 1219.4, fy_px: 1219.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -16.7056245, lat_deg: -46.0909118, height_m: 33.2, yaw_deg: 107.8, pitch_deg: 6.3,
  fx_px: 1297.6, fy_px: 1297.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -16.6895229, lat_deg: -46.0856954, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -16.6901326, lat_deg: -46.0861354, height_m: 6.7}
