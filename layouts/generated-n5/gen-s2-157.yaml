# Generated site 157 (seed 2): open harbour, coast facing 235 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-157
description: 'Generated site 157 (seed 2): open harbour, coast facing 235 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -42.59445, lat_deg: -38.4217769}
land_file: gen-s2-157_land.geojson
domain: {lon_min_deg: -42.6092978, lat_min_deg: -38.4304993, lon_max_deg: -42.5796057, lat_max_deg: -38.4130527}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 234.4
    points:
    - [-42.5904505, -38.4227229]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -42.5918567, lat_deg: -38.4191937, height_m: 16.3, yaw_deg: 254.3, pitch_deg: 3.1,
  fx_px: 1850.3, fy_px: 1850.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -42.5873465, lat_deg: -38.4247268, height_m: 23.3, yaw_deg: 236.7, pitch_deg: 7.3,
  fx_px: 1509.5, fy_px: 1509.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -42.594775, lat_deg: -38.4165498, height_m: 30.9, yaw_deg: 264.3, pitch_deg: 5.2,
  fx_px: 1677.6, fy_px: 1677.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -42.5891713, lat_deg: -38.4226766, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -42.5912129, lat_deg: -38.4231443, height_m: 5.0}
