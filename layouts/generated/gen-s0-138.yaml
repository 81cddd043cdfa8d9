# Generated site 138 (seed 0): open harbour, coast facing 351 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-138
description: 'Generated site 138 (seed 0): open harbour, coast facing 351 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 123.4292484, lat_deg: -40.6081912}
land_file: gen-s0-138_land.geojson
domain: {lon_min_deg: 123.417951, lat_min_deg: -40.6152241, lon_max_deg: 123.4405434, lat_max_deg: -40.6011572}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 231.1
    points:
    - [123.4323023, -40.6098063]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 123.4264932, lat_deg: -40.6113782, height_m: 25.0, yaw_deg: 328.4, pitch_deg: 2.4,
  fx_px: 1929.0, fy_px: 1929.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 123.4286245, lat_deg: -40.6110094, height_m: 24.4, yaw_deg: 323.6, pitch_deg: 6.5,
  fx_px: 460.1, fy_px: 460.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 123.4331549, lat_deg: -40.6107308, height_m: 33.0, yaw_deg: 353.4, pitch_deg: 5.4,
  fx_px: 2202.1, fy_px: 2202.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 123.4292039, lat_deg: -40.6108436, height_m: 25.4, yaw_deg: 14.2, pitch_deg: 7.2,
  fx_px: 1205.7, fy_px: 1205.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 123.4288385, lat_deg: -40.6109058, height_m: 31.1, yaw_deg: 24.7, pitch_deg: 1.7,
  fx_px: 517.6, fy_px: 517.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 123.4321521, lat_deg: -40.609112, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: 123.4317779, lat_deg: -40.610704, height_m: 6.4}
