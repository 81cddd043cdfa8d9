# Generated site 99 (seed 2): open harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-099
description: 'Generated site 99 (seed 2): open harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -38.676389, lat_deg: 14.9859891}
land_file: gen-s2-099_land.geojson
domain: {lon_min_deg: -38.6877203, lat_min_deg: 14.9790986, lon_max_deg: -38.665057, lat_max_deg: 14.9928789}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 202.4
    points:
    - [-38.678129, 14.987474]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -38.6786234, lat_deg: 14.9878809, height_m: 17.4, yaw_deg: 154.8, pitch_deg: 6.9,
  fx_px: 1666.2, fy_px: 1666.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -38.6819516, lat_deg: 14.9849906, height_m: 17.0, yaw_deg: 134.4, pitch_deg: 3.9,
  fx_px: 2528.9, fy_px: 2528.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -38.6740387, lat_deg: 14.9918323, height_m: 15.6, yaw_deg: 169.9, pitch_deg: 1.9,
  fx_px: 1987.7, fy_px: 1987.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -38.6778249, lat_deg: 14.9871391, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: -38.678095, lat_deg: 14.9882559, height_m: 4.5}
