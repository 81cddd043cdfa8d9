# Generated site 61 (seed 0): open harbour, coast facing 238 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-061
description: 'Generated site 61 (seed 0): open harbour, coast facing 238 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 12.7393383, lat_deg: 9.3640858}
land_file: gen-s0-061_land.geojson
domain: {lon_min_deg: 12.7308891, lat_min_deg: 9.3556574, lon_max_deg: 12.747788, lat_max_deg: 9.3725139}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 267.7
    points:
    - [12.7416219, 9.3663238]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 12.7405042, lat_deg: 9.3707907, height_m: 30.1, yaw_deg: 230.0, pitch_deg: 2.5,
  fx_px: 554.1, fy_px: 554.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 12.7431239, lat_deg: 9.3660696, height_m: 9.6, yaw_deg: 254.9, pitch_deg: 5.2,
  fx_px: 2262.4, fy_px: 2262.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 12.7411287, lat_deg: 9.3699375, height_m: 17.7, yaw_deg: 252.5, pitch_deg: 7.4,
  fx_px: 1665.8, fy_px: 1665.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 12.7467065, lat_deg: 9.3608541, height_m: 14.2, yaw_deg: 215.9, pitch_deg: 6.5,
  fx_px: 549.9, fy_px: 549.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 12.7407325, lat_deg: 9.365781, height_m: 4.3}
