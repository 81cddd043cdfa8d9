# Generated site 50 (seed 0): basin harbour, coast facing 206 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-050
description: 'Generated site 50 (seed 0): basin harbour, coast facing 206 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 122.9363585, lat_deg: 28.9748605}
land_file: gen-s0-050_land.geojson
domain: {lon_min_deg: 122.9251147, lat_min_deg: 28.9677531, lon_max_deg: 122.9476038, lat_max_deg: 28.9819671}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 263.1
    points:
    - [122.9337243, 28.9781902]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 122.9319498, lat_deg: 28.980403, height_m: 28.5, yaw_deg: 233.6, pitch_deg: 1.3,
  fx_px: 1304.5, fy_px: 1304.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 122.9386175, lat_deg: 28.9779287, height_m: 10.5, yaw_deg: 231.0, pitch_deg: 4.8,
  fx_px: 633.2, fy_px: 633.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 122.939355, lat_deg: 28.9773382, height_m: 13.4, yaw_deg: 199.6, pitch_deg: 3.6,
  fx_px: 509.8, fy_px: 509.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 122.9385413, lat_deg: 28.9778825, height_m: 26.7, yaw_deg: 179.1, pitch_deg: 1.5,
  fx_px: 2105.3, fy_px: 2105.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 122.9419163, lat_deg: 28.9759932, height_m: 15.4, yaw_deg: 218.2, pitch_deg: 1.7,
  fx_px: 515.8, fy_px: 515.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 122.9322346, lat_deg: 28.980193, height_m: 16.8, yaw_deg: 208.9, pitch_deg: 4.9,
  fx_px: 584.4, fy_px: 584.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 122.9336544, lat_deg: 28.976338, height_m: 8.0}
