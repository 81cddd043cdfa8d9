# Generated site 15 (seed 2): open harbour, coast facing 189 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-015
description: 'Generated site 15 (seed 2): open harbour, coast facing 189 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -84.8826544, lat_deg: 10.9802151}
land_file: gen-s2-015_land.geojson
domain: {lon_min_deg: -84.8920512, lat_min_deg: 10.9716172, lon_max_deg: -84.8732571, lat_max_deg: 10.9888127}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 256.9
    points:
    - [-84.8864977, 10.9830003]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -84.876872, lat_deg: 10.9832926, height_m: 25.3, yaw_deg: 195.3, pitch_deg: 1.4,
  fx_px: 1360.3, fy_px: 1360.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -84.8766942, lat_deg: 10.9832126, height_m: 26.0, yaw_deg: 198.5, pitch_deg: 7.3,
  fx_px: 1819.2, fy_px: 1819.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -84.8814092, lat_deg: 10.9839055, height_m: 19.2, yaw_deg: 205.1, pitch_deg: 2.2,
  fx_px: 505.9, fy_px: 505.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -84.8866407, lat_deg: 10.9820717, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -84.885794, lat_deg: 10.9839634, height_m: 7.9}
