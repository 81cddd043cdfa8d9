# Generated site 64 (seed 2): basin harbour, coast facing 220 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-064
description: 'Generated site 64 (seed 2): basin harbour, coast facing 220 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -82.0942713, lat_deg: -15.2786087}
land_file: gen-s2-064_land.geojson
domain: {lon_min_deg: -82.1041529, lat_min_deg: -15.2877774, lon_max_deg: -82.0843906, lat_max_deg: -15.2694396}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 260.3
    points:
    - [-82.095433, -15.2730081]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -82.0954467, lat_deg: -15.2707041, height_m: 15.2, yaw_deg: 251.7, pitch_deg: 2.8,
  fx_px: 573.8, fy_px: 573.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -82.0876983, lat_deg: -15.2774018, height_m: 34.3, yaw_deg: 229.5, pitch_deg: 5.4,
  fx_px: 628.4, fy_px: 628.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -82.0906139, lat_deg: -15.2752867, height_m: 33.9, yaw_deg: 187.1, pitch_deg: 2.9,
  fx_px: 645.6, fy_px: 645.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -82.096081, lat_deg: -15.2745448, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: -82.0954018, lat_deg: -15.2750512, height_m: 7.6}
