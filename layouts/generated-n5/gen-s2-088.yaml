# Generated site 88 (seed 2): open harbour, coast facing 18 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-088
description: 'Generated site 88 (seed 2): open harbour, coast facing 18 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -175.2916203, lat_deg: -36.1123412}
land_file: gen-s2-088_land.geojson
domain: {lon_min_deg: -175.3049047, lat_min_deg: -36.1186722, lon_max_deg: -175.278338, lat_max_deg: -36.1060087}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 237.4
    points:
    - [-175.2956606, -36.1135593]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -175.2944581, lat_deg: -36.1149556, height_m: 34.1, yaw_deg: 28.2, pitch_deg: 7.3,
  fx_px: 1431.9, fy_px: 1431.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -175.2982338, lat_deg: -36.1140874, height_m: 26.9, yaw_deg: 358.2, pitch_deg: 4.6,
  fx_px: 2411.7, fy_px: 2411.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -175.2964831, lat_deg: -36.1143067, height_m: 33.5, yaw_deg: 355.5, pitch_deg: 4.0,
  fx_px: 537.1, fy_px: 537.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -175.2966229, lat_deg: -36.1142323, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: -175.2953772, lat_deg: -36.1128344, height_m: 6.6}
