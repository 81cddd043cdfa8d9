# Generated site 7 (seed 0): open harbour, coast facing 341 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-007
description: 'Generated site 7 (seed 0): open harbour, coast facing 341 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 99.7658918, lat_deg: 35.9003096}
land_file: gen-s0-007_land.geojson
domain: {lon_min_deg: 99.7538126, lat_min_deg: 35.8909684, lon_max_deg: 99.7779738, lat_max_deg: 35.9096495}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 258.0
    points:
    - [99.7706646, 35.898099]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 99.7719544, lat_deg: 35.8970625, height_m: 22.6, yaw_deg: 330.0, pitch_deg: 2.8,
  fx_px: 459.6, fy_px: 459.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 99.7748336, lat_deg: 35.8983081, height_m: 13.7, yaw_deg: 8.2, pitch_deg: 7.8,
  fx_px: 476.3, fy_px: 476.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 99.7702938, lat_deg: 35.898996, height_m: 6.0}
