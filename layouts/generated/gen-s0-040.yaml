# Generated site 40 (seed 0): basin harbour, coast facing 331 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-040
description: 'Generated site 40 (seed 0): basin harbour, coast facing 331 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 32.5930302, lat_deg: -53.9871582}
land_file: gen-s0-040_land.geojson
domain: {lon_min_deg: 32.5771919, lat_min_deg: -53.9959918, lon_max_deg: 32.6088617, lat_max_deg: -53.9783226}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.0
    points:
    - [32.5904938, -53.9886505]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 32.6011136, lat_deg: -53.9877867, height_m: 10.7, yaw_deg: 321.9, pitch_deg: 5.6,
  fx_px: 672.5, fy_px: 672.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 32.5938066, lat_deg: -53.989537, height_m: 32.5, yaw_deg: 2.7, pitch_deg: 2.6,
  fx_px: 1550.1, fy_px: 1550.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 32.5956501, lat_deg: -53.9889916, height_m: 21.9, yaw_deg: 2.7, pitch_deg: 2.5,
  fx_px: 1624.5, fy_px: 1624.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 32.5992352, lat_deg: -53.9882805, height_m: 22.8, yaw_deg: 315.6, pitch_deg: 5.7,
  fx_px: 1216.6, fy_px: 1216.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 32.5870909, lat_deg: -53.9875054, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 32.5878943, lat_deg: -53.9872011, height_m: 7.9}
