# Generated site 14 (seed 2): open harbour, coast facing 198 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-014
description: 'Generated site 14 (seed 2): open harbour, coast facing 198 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 75.043673, lat_deg: 24.2111947}
land_file: gen-s2-014_land.geojson
domain: {lon_min_deg: 75.0311582, lat_min_deg: 24.2017183, lon_max_deg: 75.0561897, lat_max_deg: 24.2206701}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 224.0
    points:
    - [75.0459895, 24.2126236]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 75.0371465, lat_deg: 24.2160991, height_m: 30.3, yaw_deg: 212.1, pitch_deg: 6.2,
  fx_px: 550.2, fy_px: 550.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 75.0487165, lat_deg: 24.2123947, height_m: 17.3, yaw_deg: 164.0, pitch_deg: 5.3,
  fx_px: 550.1, fy_px: 550.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 75.041667, lat_deg: 24.2147718, height_m: 27.8, yaw_deg: 174.0, pitch_deg: 7.2,
  fx_px: 1492.4, fy_px: 1492.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 75.0468046, lat_deg: 24.2131801, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: 75.0457759, lat_deg: 24.2120133, height_m: 4.1}
