# Generated site 147 (seed 2): basin harbour, coast facing 68 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-147
description: 'Generated site 147 (seed 2): basin harbour, coast facing 68 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -89.1467016, lat_deg: -51.9833262}
land_file: gen-s2-147_land.geojson
domain: {lon_min_deg: -89.1605563, lat_min_deg: -51.9919229, lon_max_deg: -89.1328521, lat_max_deg: -51.9747277}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 319.7
    points:
    - [-89.1510267, -51.9808236]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -89.1495949, lat_deg: -51.9899458, height_m: 27.9, yaw_deg: 71.8, pitch_deg: 6.2,
  fx_px: 521.7, fy_px: 521.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -89.1510935, lat_deg: -51.9882305, height_m: 24.7, yaw_deg: 46.6, pitch_deg: 3.1,
  fx_px: 548.9, fy_px: 548.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -89.1523865, lat_deg: -51.9858987, height_m: 8.6, yaw_deg: 93.5, pitch_deg: 7.3,
  fx_px: 1259.8, fy_px: 1259.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -89.1486537, lat_deg: -51.9791696, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: -89.1491211, lat_deg: -51.978541, height_m: 4.9}
