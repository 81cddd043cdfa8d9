# Generated site 183 (seed 2): open harbour, coast facing 21 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-183
description: 'Generated site 183 (seed 2): open harbour, coast facing 21 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 25.2959762, lat_deg: 43.2944657}
land_file: gen-s2-183_land.geojson
domain: {lon_min_deg: 25.2831972, lat_min_deg: 43.286883, lon_max_deg: 25.3087584, lat_max_deg: 43.3020469}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 258.6
    points:
    - [25.2980531, 43.2915516]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 25.2895304, lat_deg: 43.2929036, height_m: 23.3, yaw_deg: 347.9, pitch_deg: 4.6,
  fx_px: 592.2, fy_px: 592.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 25.3003754, lat_deg: 43.2902247, height_m: 33.4, yaw_deg: 3.9, pitch_deg: 6.7,
  fx_px: 2617.5, fy_px: 2617.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 25.2881712, lat_deg: 43.2935578, height_m: 10.6, yaw_deg: 356.2, pitch_deg: 5.6,
  fx_px: 2057.4, fy_px: 2057.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 25.3019625, lat_deg: 43.2901083, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: 25.2985095, lat_deg: 43.2924415, height_m: 6.4}
