# Generated site 194 (seed 0): open harbour, coast facing 208 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-194
description: 'Generated site 194 (seed 0): open harbour, coast facing 208 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -127.9351724, lat_deg: 26.9194587}
land_file: gen-s0-194_land.geojson
domain: {lon_min_deg: -127.9470366, lat_min_deg: 26.9106139, lon_max_deg: -127.9233064, lat_max_deg: 26.9283025}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 222.9
    points:
    - [-127.9309008, 26.9214153]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -127.9287349, lat_deg: 26.9210378, height_m: 17.3, yaw_deg: 226.3, pitch_deg: 6.6,
  fx_px: 491.0, fy_px: 491.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -127.9275941, lat_deg: 26.9205783, height_m: 17.8, yaw_deg: 217.2, pitch_deg: 2.0,
  fx_px: 2445.2, fy_px: 2445.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -127.9365186, lat_deg: 26.9255257, height_m: 8.2, yaw_deg: 238.5, pitch_deg: 6.3,
  fx_px: 1319.1, fy_px: 1319.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -127.9268346, lat_deg: 26.9205725, height_m: 11.0, yaw_deg: 235.9, pitch_deg: 7.1,
  fx_px: 1324.0, fy_px: 1324.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -127.9383893, lat_deg: 26.9259761, height_m: 16.0, yaw_deg: 235.6, pitch_deg: 3.3,
  fx_px: 2263.9, fy_px: 2263.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -127.9351199, lat_deg: 26.9249934, height_m: 20.9, yaw_deg: 233.5, pitch_deg: 6.8,
  fx_px: 577.6, fy_px: 577.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -127.9388959, lat_deg: 26.9260461, height_m: 19.2, yaw_deg: 199.3, pitch_deg: 3.3,
  fx_px: 679.4, fy_px: 679.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -127.929975, lat_deg: 26.9218209, height_m: 6.1}
