# Generated site 182 (seed 0): open harbour, coast facing 130 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-182
description: 'Generated site 182 (seed 0): open harbour, coast facing 130 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 179.8668507, lat_deg: 53.7211428}
land_file: gen-s0-182_land.geojson
domain: {lon_min_deg: 179.853132, lat_min_deg: 53.7114532, lon_max_deg: 179.8805757, lat_max_deg: 53.7308307}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 219.9
    points:
    - [179.8665007, 53.7236906]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 179.8607337, lat_deg: 53.7196346, height_m: 27.8, yaw_deg: 155.6, pitch_deg: 3.0,
  fx_px: 2301.8, fy_px: 2301.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 179.8632659, lat_deg: 53.7217666, height_m: 12.0, yaw_deg: 153.8, pitch_deg: 4.5,
  fx_px: 1221.1, fy_px: 1221.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 179.8661701, lat_deg: 53.7245666, height_m: 5.1}
