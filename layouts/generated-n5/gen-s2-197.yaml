# Generated site 197 (seed 2): open harbour, coast facing 235 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-197
description: 'Generated site 197 (seed 2): open harbour, coast facing 235 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 48.6369805, lat_deg: 11.8860894}
land_file: gen-s2-197_land.geojson
domain: {lon_min_deg: 48.6266495, lat_min_deg: 11.8778627, lon_max_deg: 48.6473121, lat_max_deg: 11.8943158}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 205.2
    points:
    - [48.6390933, 11.8908324]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 48.6387494, lat_deg: 11.8921063, height_m: 24.7, yaw_deg: 213.8, pitch_deg: 1.0,
  fx_px: 549.2, fy_px: 549.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 48.6428788, lat_deg: 11.8863941, height_m: 12.1, yaw_deg: 260.9, pitch_deg: 4.4,
  fx_px: 2482.6, fy_px: 2482.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 48.6417463, lat_deg: 11.8885792, height_m: 23.3, yaw_deg: 228.8, pitch_deg: 1.8,
  fx_px: 1242.9, fy_px: 1242.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 48.6398986, lat_deg: 11.8907201, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: 48.6386986, lat_deg: 11.8905647, height_m: 7.7}
