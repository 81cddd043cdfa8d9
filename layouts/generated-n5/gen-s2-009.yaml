# Generated site 9 (seed 2): open harbour, coast facing 78 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-009
description: 'Generated site 9 (seed 2): open harbour, coast facing 78 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -34.1582744, lat_deg: -29.0868953}
land_file: gen-s2-009_land.geojson
domain: {lon_min_deg: -34.1707621, lat_min_deg: -29.0938714, lon_max_deg: -34.1457883, lat_max_deg: -29.0799179}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.8
    points:
    - [-34.1602017, -29.0870178]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -34.1606229, lat_deg: -29.0895943, height_m: 19.5, yaw_deg: 49.6, pitch_deg: 5.4,
  fx_px: 1719.3, fy_px: 1719.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -34.1612286, lat_deg: -29.0867256, height_m: 22.4, yaw_deg: 58.1, pitch_deg: 1.9,
  fx_px: 571.5, fy_px: 571.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -34.1601818, lat_deg: -29.0909757, height_m: 24.6, yaw_deg: 71.8, pitch_deg: 6.2,
  fx_px: 549.4, fy_px: 549.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -34.1611937, lat_deg: -29.0866527, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -34.1594708, lat_deg: -29.0868786, height_m: 7.7}
