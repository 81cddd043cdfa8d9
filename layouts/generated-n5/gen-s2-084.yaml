# Generated site 84 (seed 2): basin harbour, coast facing 351 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-084
description: 'Generated site 84 (seed 2): basin harbour, coast facing 351 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 160.5407973, lat_deg: -4.3756985}
land_file: gen-s2-084_land.geojson
domain: {lon_min_deg: 160.5302421, lat_min_deg: -4.3853419, lon_max_deg: 160.5513522, lat_max_deg: -4.3660549}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 305.2
    points:
    - [160.5427063, -4.3781208]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 160.5471327, lat_deg: -4.3791643, height_m: 17.4, yaw_deg: 18.6, pitch_deg: 3.4,
  fx_px: 507.2, fy_px: 507.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 160.5483166, lat_deg: -4.3789334, height_m: 15.1, yaw_deg: 325.8, pitch_deg: 6.8,
  fx_px: 1923.3, fy_px: 1923.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 160.5449469, lat_deg: -4.379129, height_m: 27.3, yaw_deg: 345.6, pitch_deg: 6.8,
  fx_px: 1389.6, fy_px: 1389.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 160.5412408, lat_deg: -4.3769766, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: 160.5405523, lat_deg: -4.3771219, height_m: 4.6}
