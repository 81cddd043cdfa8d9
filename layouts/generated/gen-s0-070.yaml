# Generated site 70 (seed 0): estuary harbour, coast facing 3 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-070
description: 'Generated site 70 (seed 0): estuary harbour, coast facing 3 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -114.5456282, lat_deg: 54.8590466}
land_file: gen-s0-070_land.geojson
domain: {lon_min_deg: -114.5623966, lat_min_deg: 54.852662, lon_max_deg: -114.5288546, lat_max_deg: 54.865429}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 200.2
    points:
    - [-114.5412544, 54.8607186]
    - [-114.5455376, 54.8194123]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -114.5491416, lat_deg: 54.858006, height_m: 20.8, yaw_deg: 21.3, pitch_deg: 5.2,
  fx_px: 1641.4, fy_px: 1641.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -114.5450292, lat_deg: 54.8582282, height_m: 27.1, yaw_deg: 7.1, pitch_deg: 3.0,
  fx_px: 1977.7, fy_px: 1977.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -114.5374625, lat_deg: 54.8579015, height_m: 14.8, yaw_deg: 27.9, pitch_deg: 4.9,
  fx_px: 1147.3, fy_px: 1147.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -114.5452065, lat_deg: 54.858269, height_m: 27.0, yaw_deg: 339.4, pitch_deg: 2.1,
  fx_px: 742.9, fy_px: 742.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -114.5477394, lat_deg: 54.8580824, height_m: 20.4, yaw_deg: 355.3, pitch_deg: 7.4,
  fx_px: 1638.1, fy_px: 1638.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -114.5486978, lat_deg: 54.8579603, height_m: 31.5, yaw_deg: 353.4, pitch_deg: 3.5,
  fx_px: 610.9, fy_px: 610.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -114.5393208, lat_deg: 54.8604449, height_m: 4.4}
