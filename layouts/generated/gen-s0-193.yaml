# Generated site 193 (seed 0): basin harbour, coast facing 154 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-193
description: 'Generated site 193 (seed 0): basin harbour, coast facing 154 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 123.6884749, lat_deg: -38.0310129}
land_file: gen-s0-193_land.geojson
domain: {lon_min_deg: 123.6751073, lat_min_deg: -38.040276, lon_max_deg: 123.7018392, lat_max_deg: -38.0217483}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 303.6
    points:
    - [123.6873776, -38.0282737]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 123.6924649, lat_deg: -38.0248315, height_m: 24.9, yaw_deg: 132.4, pitch_deg: 6.4,
  fx_px: 554.8, fy_px: 554.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 123.6889012, lat_deg: -38.0255029, height_m: 33.0, yaw_deg: 172.0, pitch_deg: 2.1,
  fx_px: 1271.4, fy_px: 1271.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 123.6828543, lat_deg: -38.0283709, height_m: 9.8, yaw_deg: 147.3, pitch_deg: 5.1,
  fx_px: 1523.4, fy_px: 1523.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 123.6815263, lat_deg: -38.0288148, height_m: 31.7, yaw_deg: 188.2, pitch_deg: 7.0,
  fx_px: 650.0, fy_px: 650.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 123.6914814, lat_deg: -38.025158, height_m: 32.6, yaw_deg: 176.5, pitch_deg: 2.4,
  fx_px: 1415.4, fy_px: 1415.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 123.6901526, lat_deg: -38.0293356, height_m: 6.3}
