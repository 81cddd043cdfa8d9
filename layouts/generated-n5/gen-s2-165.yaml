# Generated site 165 (seed 2): estuary harbour, coast facing 41 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-165
description: 'Generated site 165 (seed 2): estuary harbour, coast facing 41 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 165.6397785, lat_deg: 27.036123}
land_file: gen-s2-165_land.geojson
domain: {lon_min_deg: 165.6276284, lat_min_deg: 27.0273915, lon_max_deg: 165.6519305, lat_max_deg: 27.0448535}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 169.2
    points:
    - [165.636604, 27.0359912]
    - [165.6025641, 27.0015197]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 165.6310511, lat_deg: 27.0361003, height_m: 19.5, yaw_deg: 26.8, pitch_deg: 8.0,
  fx_px: 678.9, fy_px: 678.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 165.6359454, lat_deg: 27.0330132, height_m: 25.5, yaw_deg: 25.7, pitch_deg: 5.6,
  fx_px: 696.2, fy_px: 696.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 165.6329214, lat_deg: 27.0349779, height_m: 28.0, yaw_deg: 27.3, pitch_deg: 4.8,
  fx_px: 601.4, fy_px: 601.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 165.6371662, lat_deg: 27.0352687, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: 165.6345427, lat_deg: 27.032486, height_m: 7.5}
