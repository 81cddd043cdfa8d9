# Generated site 69 (seed 0): open harbour, coast facing 224 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-069
description: 'Generated site 69 (seed 0): open harbour, coast facing 224 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 105.4590366, lat_deg: -43.5625557}
land_file: gen-s0-069_land.geojson
domain: {lon_min_deg: 105.4453074, lat_min_deg: -43.569791, lon_max_deg: 105.4727626, lat_max_deg: -43.5553187}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 211.7
    points:
    - [105.4646618, -43.5619115]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 105.4596155, lat_deg: -43.5576415, height_m: 23.0, yaw_deg: 228.5, pitch_deg: 5.8,
  fx_px: 2060.0, fy_px: 2060.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 105.4618179, lat_deg: -43.5586526, height_m: 23.2, yaw_deg: 207.0, pitch_deg: 6.8,
  fx_px: 1188.0, fy_px: 1188.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 105.4641577, lat_deg: -43.5622922, height_m: 4.4}
