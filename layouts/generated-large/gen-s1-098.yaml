# Generated site 98 (seed 1): basin harbour, coast facing 71 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-098
description: 'Generated site 98 (seed 1): basin harbour, coast facing 71 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -131.5523282, lat_deg: 42.572317}
land_file: gen-s1-098_land.geojson
domain: {lon_min_deg: -131.5641367, lat_min_deg: 42.5649707, lon_max_deg: -131.540517, lat_max_deg: 42.5796621}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.9
    points:
    - [-131.5536911, 42.5710452]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -131.5569825, lat_deg: 42.5739193, height_m: 25.4, yaw_deg: 56.4, pitch_deg: 7.2,
  fx_px: 545.0, fy_px: 545.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -131.5576575, lat_deg: 42.5739254, height_m: 27.8, yaw_deg: 53.5, pitch_deg: 7.7,
  fx_px: 473.1, fy_px: 473.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -131.5537891, lat_deg: 42.5660883, height_m: 29.3, yaw_deg: 98.6, pitch_deg: 5.6,
  fx_px: 579.7, fy_px: 579.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -131.5570241, lat_deg: 42.5735282, height_m: 14.0, yaw_deg: 86.5, pitch_deg: 4.3,
  fx_px: 2599.6, fy_px: 2599.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -131.5526761, lat_deg: 42.5732805, height_m: 6.5}
