# Generated site 150 (seed 0): basin harbour, coast facing 145 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-150
description: 'Generated site 150 (seed 0): basin harbour, coast facing 145 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -166.1443282, lat_deg: 56.4791673}
land_file: gen-s0-150_land.geojson
domain: {lon_min_deg: -166.1598379, lat_min_deg: 56.4699102, lon_max_deg: -166.1288109, lat_max_deg: 56.4884224}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 246.5
    points:
    - [-166.1486285, 56.4781163]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -166.1409885, lat_deg: 56.4815665, height_m: 16.7, yaw_deg: 154.5, pitch_deg: 2.2,
  fx_px: 751.5, fy_px: 751.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -166.1520322, lat_deg: 56.4783773, height_m: 25.6, yaw_deg: 127.7, pitch_deg: 7.2,
  fx_px: 1909.6, fy_px: 1909.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -166.1477891, lat_deg: 56.4800202, height_m: 33.7, yaw_deg: 125.1, pitch_deg: 3.8,
  fx_px: 2024.7, fy_px: 2024.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -166.1393645, lat_deg: 56.4823703, height_m: 26.8, yaw_deg: 171.1, pitch_deg: 2.9,
  fx_px: 497.8, fy_px: 497.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -166.1384264, lat_deg: 56.4829521, height_m: 11.3, yaw_deg: 154.6, pitch_deg: 4.0,
  fx_px: 628.6, fy_px: 628.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -166.1452958, lat_deg: 56.4776343, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -166.1460944, lat_deg: 56.4772857, height_m: 6.8}
