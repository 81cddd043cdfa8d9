# Generated site 199 (seed 0): open harbour, coast facing 114 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-199
description: 'Generated site 199 (seed 0): open harbour, coast facing 114 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -40.1379306, lat_deg: -8.1676146}
land_file: gen-s0-199_land.geojson
domain: {lon_min_deg: -40.1488648, lat_min_deg: -8.1765056, lon_max_deg: -40.1269968, lat_max_deg: -8.1587232}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 202.7
    points:
    - [-40.140199, -8.1686644]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -40.1410421, lat_deg: -8.1693922, height_m: 11.9, yaw_deg: 125.4, pitch_deg: 5.8,
  fx_px: 1973.8, fy_px: 1973.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -40.1376533, lat_deg: -8.1619256, height_m: 9.9, yaw_deg: 120.2, pitch_deg: 6.4,
  fx_px: 2203.4, fy_px: 2203.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -40.142831, lat_deg: -8.1727805, height_m: 18.5, yaw_deg: 85.5, pitch_deg: 2.1,
  fx_px: 607.8, fy_px: 607.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -40.1370725, lat_deg: -8.1603526, height_m: 20.0, yaw_deg: 97.5, pitch_deg: 5.1,
  fx_px: 1815.8, fy_px: 1815.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -40.1404974, lat_deg: -8.1679385, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -40.1397872, lat_deg: -8.1688467, height_m: 6.6}
