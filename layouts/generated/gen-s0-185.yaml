# Generated site 185 (seed 0): open harbour, coast facing 52 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-185
description: 'Generated site 185 (seed 0): open harbour, coast facing 52 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 114.0611214, lat_deg: -58.9472307}
land_file: gen-s0-185_land.geojson
domain: {lon_min_deg: 114.0404272, lat_min_deg: -58.9545519, lon_max_deg: 114.0818068, lat_max_deg: -58.9399062}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 237.2
    points:
    - [114.062221, -58.9485374]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 114.0618068, lat_deg: -58.9497188, height_m: 29.5, yaw_deg: 61.9, pitch_deg: 5.5,
  fx_px: 2416.1, fy_px: 2416.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 114.0636965, lat_deg: -58.9520565, height_m: 11.4, yaw_deg: 26.6, pitch_deg: 8.0,
  fx_px: 1335.7, fy_px: 1335.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 114.0636633, lat_deg: -58.9522254, height_m: 28.7, yaw_deg: 39.3, pitch_deg: 3.1,
  fx_px: 631.0, fy_px: 631.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 114.0601977, lat_deg: -58.9488136, height_m: 34.1, yaw_deg: 61.7, pitch_deg: 4.0,
  fx_px: 1220.8, fy_px: 1220.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 114.0634693, lat_deg: -58.9517296, height_m: 18.4, yaw_deg: 46.1, pitch_deg: 2.7,
  fx_px: 1634.5, fy_px: 1634.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 114.0524661, lat_deg: -58.9443047, height_m: 33.6, yaw_deg: 32.2, pitch_deg: 2.0,
  fx_px: 1278.9, fy_px: 1278.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 114.0650134, lat_deg: -58.9529822, height_m: 22.4, yaw_deg: 26.4, pitch_deg: 3.5,
  fx_px: 2448.2, fy_px: 2448.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 114.0602489, lat_deg: -58.9486513, height_m: 7.0}
