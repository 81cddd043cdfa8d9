# Generated site 146 (seed 0): open harbour, coast facing 251 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-146
description: 'Generated site 146 (seed 0): open harbour, coast facing 251 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 168.7219951, lat_deg: 36.4007142}
land_file: gen-s0-146_land.geojson
domain: {lon_min_deg: 168.7119164, lat_min_deg: 36.3941557, lon_max_deg: 168.7320755, lat_max_deg: 36.4072719}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 253.0
    points:
    - [168.7239008, 36.3986805]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 168.72428, lat_deg: 36.400601, height_m: 9.4, yaw_deg: 264.2, pitch_deg: 6.3,
  fx_px: 457.9, fy_px: 457.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 168.7248864, lat_deg: 36.3993132, height_m: 34.4, yaw_deg: 243.2, pitch_deg: 7.0,
  fx_px: 1419.8, fy_px: 1419.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 168.7256079, lat_deg: 36.3972346, height_m: 20.0, yaw_deg: 269.2, pitch_deg: 2.6,
  fx_px: 1325.1, fy_px: 1325.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 168.7223929, lat_deg: 36.403222, height_m: 20.3, yaw_deg: 215.9, pitch_deg: 2.0,
  fx_px: 1720.4, fy_px: 1720.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 168.7228473, lat_deg: 36.3983847, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 168.7253105, lat_deg: 36.3985039, height_m: 5.9}
