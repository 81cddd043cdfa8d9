# Generated site 156 (seed 0): basin harbour, coast facing 224 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-156
description: 'Generated site 156 (seed 0): basin harbour, coast facing 224 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -52.5008473, lat_deg: 52.0693244}
land_file: gen-s0-156_land.geojson
domain: {lon_min_deg: -52.5195097, lat_min_deg: 52.0626782, lon_max_deg: -52.4821794, lat_max_deg: 52.0759677}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 325.0
    points:
    - [-52.497503, 52.0701748]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -52.5027322, lat_deg: 52.0754525, height_m: 24.3, yaw_deg: 207.3, pitch_deg: 5.8,
  fx_px: 1686.9, fy_px: 1686.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -52.5018442, lat_deg: 52.075122, height_m: 23.7, yaw_deg: 248.6, pitch_deg: 3.1,
  fx_px: 1180.7, fy_px: 1180.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -52.501046, lat_deg: 52.0747507, height_m: 15.5, yaw_deg: 206.4, pitch_deg: 7.4,
  fx_px: 1592.7, fy_px: 1592.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -52.4977523, lat_deg: 52.0675611, height_m: 5.7}
