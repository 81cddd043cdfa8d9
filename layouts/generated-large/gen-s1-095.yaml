# Generated site 95 (seed 1): basin harbour, coast facing 315 deg, 10 camera(s) and 3 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-095
description: 'Generated site 95 (seed 1): basin harbour, coast facing 315 deg, 10 camera(s) and 3 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -146.056769, lat_deg: -39.1207462}
land_file: gen-s1-095_land.geojson
domain: {lon_min_deg: -146.0710129, lat_min_deg: -39.1296392, lon_max_deg: -146.0425287, lat_max_deg: -39.1118514}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 318.1
    points:
    - [-146.0564898, -39.1256944]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -146.0444961, lat_deg: -39.1189626, height_m: 19.8, yaw_deg: 283.0, pitch_deg: 6.4,
  fx_px: 2505.1, fy_px: 2505.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -146.0439676, lat_deg: -39.1190182, height_m: 19.2, yaw_deg: 300.0, pitch_deg: 7.3,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -146.0441963, lat_deg: -39.1187639, height_m: 22.2, yaw_deg: 299.2, pitch_deg: 6.0,
  fx_px: 2403.0, fy_px: 2403.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -146.0563854, lat_deg: -39.1278972, height_m: 23.0, yaw_deg: 340.5, pitch_deg: 3.0,
  fx_px: 1739.9, fy_px: 1739.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -146.056503, lat_deg: -39.1280363, height_m: 21.7, yaw_deg: 337.3, pitch_deg: 2.4,
  fx_px: 1867.2, fy_px: 1867.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -146.0549769, lat_deg: -39.1264068, height_m: 10.6, yaw_deg: 289.0, pitch_deg: 6.1,
  fx_px: 2558.6, fy_px: 2558.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -146.0475543, lat_deg: -39.1208984, height_m: 34.4, yaw_deg: 302.2, pitch_deg: 6.2,
  fx_px: 1963.9, fy_px: 1963.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -146.0461091, lat_deg: -39.119693, height_m: 25.0, yaw_deg: 329.7, pitch_deg: 1.9,
  fx_px: 2146.1, fy_px: 2146.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -146.0488448, lat_deg: -39.1223594, height_m: 29.4, yaw_deg: 300.9, pitch_deg: 6.6,
  fx_px: 2177.1, fy_px: 2177.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -146.0545055, lat_deg: -39.1260327, height_m: 33.7, yaw_deg: 335.9, pitch_deg: 6.9,
  fx_px: 1240.7, fy_px: 1240.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -146.0592012, lat_deg: -39.1255395, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: -146.059108, lat_deg: -39.1255218, height_m: 7.6}
- {type: lidar, name: lidar_3, lon_deg: -146.0596959, lat_deg: -39.125972, height_m: 5.9}
