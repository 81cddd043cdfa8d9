# Generated site 88 (seed 0): open harbour, coast facing 247 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-088
description: 'Generated site 88 (seed 0): open harbour, coast facing 247 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 159.0285004, lat_deg: 45.7653502}
land_file: gen-s0-088_land.geojson
domain: {lon_min_deg: 159.0117978, lat_min_deg: 45.7580731, lon_max_deg: 159.0452073, lat_max_deg: 45.7726248}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 254.7
    points:
    - [159.0344097, 45.7633086]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 159.0344673, lat_deg: 45.7668911, height_m: 14.2, yaw_deg: 216.8, pitch_deg: 5.3,
  fx_px: 2245.4, fy_px: 2245.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 159.0352836, lat_deg: 45.7645647, height_m: 33.5, yaw_deg: 243.0, pitch_deg: 6.7,
  fx_px: 495.2, fy_px: 495.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 159.0370085, lat_deg: 45.7624366, height_m: 29.8, yaw_deg: 232.3, pitch_deg: 5.6,
  fx_px: 2100.9, fy_px: 2100.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 159.0332083, lat_deg: 45.7629471, height_m: 5.0}
