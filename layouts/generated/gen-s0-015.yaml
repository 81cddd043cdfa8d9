# Generated site 15 (seed 0): open harbour, coast facing 354 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-015
description: 'Generated site 15 (seed 0): open harbour, coast facing 354 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -75.2409482, lat_deg: 33.1412153}
land_file: gen-s0-015_land.geojson
domain: {lon_min_deg: -75.2513849, lat_min_deg: 33.132207, lon_max_deg: -75.2305094, lat_max_deg: 33.1502227}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 218.3
    points:
    - [-75.2399896, 33.1399684]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -75.2452526, lat_deg: 33.1393132, height_m: 25.0, yaw_deg: 327.4, pitch_deg: 2.6,
  fx_px: 1266.7, fy_px: 1266.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -75.2343556, lat_deg: 33.14036, height_m: 27.2, yaw_deg: 333.3, pitch_deg: 6.1,
  fx_px: 1273.6, fy_px: 1273.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -75.2421957, lat_deg: 33.1390033, height_m: 9.9, yaw_deg: 331.5, pitch_deg: 5.4,
  fx_px: 1316.1, fy_px: 1316.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -75.2408916, lat_deg: 33.1391175, height_m: 21.8, yaw_deg: 334.5, pitch_deg: 6.8,
  fx_px: 1518.7, fy_px: 1518.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -75.2400639, lat_deg: 33.1405541, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: -75.24054, lat_deg: 33.1392088, height_m: 5.8}
