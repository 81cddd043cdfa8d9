# Generated site 14 (seed 0): open harbour, coast facing 42 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-014
description: 'Generated site 14 (seed 0): open harbour, coast facing 42 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -99.153378, lat_deg: 59.2721722}
land_file: gen-s0-014_land.geojson
domain: {lon_min_deg: -99.175396, lat_min_deg: 59.2623152, lon_max_deg: -99.1313473, lat_max_deg: 59.2820256}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 268.6
    points:
    - [-99.1529051, 59.2658993]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -99.1584356, lat_deg: 59.2677473, height_m: 25.3, yaw_deg: 40.3, pitch_deg: 1.2,
  fx_px: 1722.6, fy_px: 1722.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -99.1529503, lat_deg: 59.2645419, height_m: 19.5, yaw_deg: 73.0, pitch_deg: 3.2,
  fx_px: 627.9, fy_px: 627.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -99.1571031, lat_deg: 59.2666339, height_m: 4.3}
