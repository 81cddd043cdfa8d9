# Generated site 105 (seed 0): open harbour, coast facing 165 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-105
description: 'Generated site 105 (seed 0): open harbour, coast facing 165 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -12.4162227, lat_deg: 59.2406678}
land_file: gen-s0-105_land.geojson
domain: {lon_min_deg: -12.4378882, lat_min_deg: 59.2331543, lon_max_deg: -12.3945476, lat_max_deg: 59.2481776}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 214.7
    points:
    - [-12.4204687, 59.2424619]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -12.4243093, lat_deg: 59.2432976, height_m: 29.0, yaw_deg: 169.4, pitch_deg: 2.3,
  fx_px: 1149.7, fy_px: 1149.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -12.4171909, lat_deg: 59.2439041, height_m: 18.6, yaw_deg: 146.8, pitch_deg: 6.9,
  fx_px: 747.8, fy_px: 747.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -12.4139676, lat_deg: 59.2438209, height_m: 29.5, yaw_deg: 178.9, pitch_deg: 1.6,
  fx_px: 633.2, fy_px: 633.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -12.4187347, lat_deg: 59.2437341, height_m: 27.4, yaw_deg: 152.3, pitch_deg: 4.0,
  fx_px: 521.2, fy_px: 521.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -12.4201861, lat_deg: 59.2419273, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -12.4196276, lat_deg: 59.2433838, height_m: 5.5}
