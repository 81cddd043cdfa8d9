# Generated site 110 (seed 0): open harbour, coast facing 328 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-110
description: 'Generated site 110 (seed 0): open harbour, coast facing 328 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 179.5263509, lat_deg: 2.0223182}
land_file: gen-s0-110_land.geojson
domain: {lon_min_deg: 179.5176353, lat_min_deg: 2.015004, lon_max_deg: 179.5350666, lat_max_deg: 2.0296324}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 261.7
    points:
    - [179.5293191, 2.0222718]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 179.5314319, lat_deg: 2.0221024, height_m: 20.9, yaw_deg: 314.9, pitch_deg: 7.5,
  fx_px: 1836.6, fy_px: 1836.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 179.5303803, lat_deg: 2.0214838, height_m: 17.6, yaw_deg: 301.6, pitch_deg: 2.5,
  fx_px: 586.1, fy_px: 586.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 179.5269414, lat_deg: 2.0192719, height_m: 32.5, yaw_deg: 1.6, pitch_deg: 4.0,
  fx_px: 491.4, fy_px: 491.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 179.532445, lat_deg: 2.0227388, height_m: 27.9, yaw_deg: 319.3, pitch_deg: 3.8,
  fx_px: 1332.0, fy_px: 1332.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 179.5288078, lat_deg: 2.02311, height_m: 4.6}
