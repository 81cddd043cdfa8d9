# Generated site 3 (seed 0): open harbour, coast facing 160 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-003
description: 'Generated site 3 (seed 0): open harbour, coast facing 160 deg, 4 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 48.5413694, lat_deg: -0.3537346}
land_file: gen-s0-003_land.geojson
domain: {lon_min_deg: 48.5305345, lat_min_deg: -0.3607143, lon_max_deg: 48.5522042, lat_max_deg: -0.3467549}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 274.5
    points:
    - [48.5418943, -0.3520614]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 48.5437669, lat_deg: -0.3499155, height_m: 28.6, yaw_deg: 127.0, pitch_deg: 1.6,
  fx_px: 501.5, fy_px: 501.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 48.5368436, lat_deg: -0.3533086, height_m: 21.6, yaw_deg: 142.6, pitch_deg: 8.0,
  fx_px: 492.9, fy_px: 492.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 48.5449244, lat_deg: -0.3496574, height_m: 34.4, yaw_deg: 133.3, pitch_deg: 3.5,
  fx_px: 1818.1, fy_px: 1818.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 48.5381619, lat_deg: -0.3529477, height_m: 15.3, yaw_deg: 151.4, pitch_deg: 4.3,
  fx_px: 629.2, fy_px: 629.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 48.5422727, lat_deg: -0.353092, height_m: 4.2}
