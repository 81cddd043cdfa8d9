# Generated site 197 (seed 0): open harbour, coast facing 26 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-197
description: 'Generated site 197 (seed 0): open harbour, coast facing 26 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -34.301973, lat_deg: -29.1068718}
land_file: gen-s0-197_land.geojson
domain: {lon_min_deg: -34.3128424, lat_min_deg: -29.114728, lon_max_deg: -34.2911052, lat_max_deg: -29.0990148}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 263.9
    points:
    - [-34.3039543, -29.1103652]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -34.3012048, lat_deg: -29.1121921, height_m: 28.0, yaw_deg: 47.4, pitch_deg: 1.2,
  fx_px: 1812.8, fy_px: 1812.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -34.3024572, lat_deg: -29.1117761, height_m: 15.0, yaw_deg: 38.5, pitch_deg: 5.8,
  fx_px: 490.3, fy_px: 490.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -34.3099104, lat_deg: -29.108192, height_m: 24.8, yaw_deg: 23.4, pitch_deg: 2.4,
  fx_px: 1329.6, fy_px: 1329.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -34.2991005, lat_deg: -29.1127655, height_m: 16.4, yaw_deg: 0.3, pitch_deg: 3.5,
  fx_px: 531.0, fy_px: 531.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -34.3051763, lat_deg: -29.1112748, height_m: 30.7, yaw_deg: 11.0, pitch_deg: 5.0,
  fx_px: 1670.2, fy_px: 1670.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -34.3081281, lat_deg: -29.1090868, height_m: 30.9, yaw_deg: 57.7, pitch_deg: 7.5,
  fx_px: 698.3, fy_px: 698.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -34.3006696, lat_deg: -29.112237, height_m: 14.1, yaw_deg: 30.4, pitch_deg: 2.2,
  fx_px: 1487.8, fy_px: 1487.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -34.3034582, lat_deg: -29.109464, height_m: 7.0}
