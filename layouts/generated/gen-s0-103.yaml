# Generated site 103 (seed 0): open harbour, coast facing 69 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-103
description: 'Generated site 103 (seed 0): open harbour, coast facing 69 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -79.6716333, lat_deg: 10.7042229}
land_file: gen-s0-103_land.geojson
domain: {lon_min_deg: -79.6823958, lat_min_deg: 10.6968228, lon_max_deg: -79.6608702, lat_max_deg: 10.7116227}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 243.0
    points:
    - [-79.6740191, 10.7009479]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -79.6750356, lat_deg: 10.7026002, height_m: 19.3, yaw_deg: 37.8, pitch_deg: 1.2,
  fx_px: 1621.3, fy_px: 1621.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -79.6774408, lat_deg: 10.7068108, height_m: 13.6, yaw_deg: 91.2, pitch_deg: 5.5,
  fx_px: 603.5, fy_px: 603.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -79.674789, lat_deg: 10.6996357, height_m: 15.9, yaw_deg: 54.6, pitch_deg: 1.5,
  fx_px: 1223.2, fy_px: 1223.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -79.6747559, lat_deg: 10.699416, height_m: 24.0, yaw_deg: 99.8, pitch_deg: 1.8,
  fx_px: 1254.9, fy_px: 1254.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -79.6746989, lat_deg: 10.6995151, height_m: 28.8, yaw_deg: 75.7, pitch_deg: 1.5,
  fx_px: 2048.9, fy_px: 2048.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -79.6750937, lat_deg: 10.7011265, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: -79.6732494, lat_deg: 10.7012353, height_m: 6.1}
