# Generated site 1 (seed 2): basin harbour, coast facing 171 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-001
description: 'Generated site 1 (seed 2): basin harbour, coast facing 171 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 127.794781, lat_deg: -35.3381608}
land_file: gen-s2-001_land.geojson
domain: {lon_min_deg: 127.7806307, lat_min_deg: -35.3446209, lon_max_deg: 127.8089291, lat_max_deg: -35.331699}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 338.2
    points:
    - [127.7961333, -35.3360109]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 127.7960121, lat_deg: -35.3344311, height_m: 14.1, yaw_deg: 187.7, pitch_deg: 2.5,
  fx_px: 758.4, fy_px: 758.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 127.7887085, lat_deg: -35.3356138, height_m: 23.1, yaw_deg: 204.1, pitch_deg: 1.9,
  fx_px: 683.8, fy_px: 683.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 127.7913719, lat_deg: -35.3350076, height_m: 34.2, yaw_deg: 146.9, pitch_deg: 5.7,
  fx_px: 1692.8, fy_px: 1692.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 127.7981789, lat_deg: -35.3376274, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: 127.7988997, lat_deg: -35.3375012, height_m: 5.7}
