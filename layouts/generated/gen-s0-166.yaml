# Generated site 166 (seed 0): basin harbour, coast facing 67 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-166
description: 'Generated site 166 (seed 0): basin harbour, coast facing 67 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 85.2249021, lat_deg: -5.7983794}
land_file: gen-s0-166_land.geojson
domain: {lon_min_deg: 85.2132037, lat_min_deg: -5.8054512, lon_max_deg: 85.2366001, lat_max_deg: -5.7913074}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 297.1
    points:
    - [85.2238127, -5.7977909]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 85.2253283, lat_deg: -5.8040006, height_m: 25.4, yaw_deg: 53.8, pitch_deg: 1.2,
  fx_px: 695.2, fy_px: 695.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 85.2220391, lat_deg: -5.7970362, height_m: 17.5, yaw_deg: 43.0, pitch_deg: 3.6,
  fx_px: 2566.8, fy_px: 2566.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 85.2248436, lat_deg: -5.7962375, height_m: 7.2}
