# Generated site 42 (seed 0): basin harbour, coast facing 205 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-042
description: 'Generated site 42 (seed 0): basin harbour, coast facing 205 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -154.9260419, lat_deg: 45.3683239}
land_file: gen-s0-042_land.geojson
domain: {lon_min_deg: -154.9422908, lat_min_deg: 45.3615166, lon_max_deg: -154.9097891, lat_max_deg: 45.3751288}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 233.7
    points:
    - [-154.9241007, 45.3681952]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -154.9324174, lat_deg: 45.371752, height_m: 34.3, yaw_deg: 175.2, pitch_deg: 6.6,
  fx_px: 516.0, fy_px: 516.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -154.9222474, lat_deg: 45.3687119, height_m: 28.2, yaw_deg: 209.2, pitch_deg: 1.2,
  fx_px: 1231.2, fy_px: 1231.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -154.9272944, lat_deg: 45.371077, height_m: 29.6, yaw_deg: 222.8, pitch_deg: 2.8,
  fx_px: 504.3, fy_px: 504.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -154.9241409, lat_deg: 45.3696106, height_m: 33.0, yaw_deg: 232.3, pitch_deg: 3.6,
  fx_px: 502.4, fy_px: 502.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -154.9236685, lat_deg: 45.3694521, height_m: 10.9, yaw_deg: 198.6, pitch_deg: 6.7,
  fx_px: 1147.6, fy_px: 1147.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -154.930197, lat_deg: 45.3712714, height_m: 22.8, yaw_deg: 210.8, pitch_deg: 4.6,
  fx_px: 2164.9, fy_px: 2164.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -154.9242863, lat_deg: 45.3666736, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -154.9234853, lat_deg: 45.3664474, height_m: 4.7}
