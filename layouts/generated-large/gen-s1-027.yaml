# Generated site 27 (seed 1): open harbour, coast facing 201 deg, 25 camera(s) and 14 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-027
description: 'Generated site 27 (seed 1): open harbour, coast facing 201 deg, 25 camera(s) and 14 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -23.7678901, lat_deg: -52.0079137}
land_file: gen-s1-027_land.geojson
domain: {lon_min_deg: -23.78256, lat_min_deg: -52.0167821, lon_max_deg: -23.753226, lat_max_deg: -51.9990435}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 273.1
    points:
    - [-23.7619714, -52.006226]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -23.7675492, lat_deg: -52.0035512, height_m: 11.3, yaw_deg: 210.6, pitch_deg: 7.7,
  fx_px: 1241.9, fy_px: 1241.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -23.7674168, lat_deg: -52.0034495, height_m: 11.6, yaw_deg: 201.3, pitch_deg: 7.9,
  fx_px: 1470.0, fy_px: 1470.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -23.7676875, lat_deg: -52.0032939, height_m: 13.4, yaw_deg: 203.6, pitch_deg: 7.8,
  fx_px: 1485.2, fy_px: 1485.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -23.7668072, lat_deg: -52.0037648, height_m: 9.0, yaw_deg: 196.5, pitch_deg: 6.9,
  fx_px: 1651.4, fy_px: 1651.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -23.7657253, lat_deg: -52.0037482, height_m: 9.8, yaw_deg: 206.7, pitch_deg: 7.1,
  fx_px: 1496.5, fy_px: 1496.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -23.7589346, lat_deg: -52.0055845, height_m: 29.3, yaw_deg: 174.4, pitch_deg: 4.1,
  fx_px: 653.2, fy_px: 653.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -23.7588441, lat_deg: -52.0053731, height_m: 26.7, yaw_deg: 168.0, pitch_deg: 3.6,
  fx_px: 623.4, fy_px: 623.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -23.758509, lat_deg: -52.0053807, height_m: 28.4, yaw_deg: 169.4, pitch_deg: 4.2,
  fx_px: 679.4, fy_px: 679.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -23.7637072, lat_deg: -52.0046411, height_m: 34.6, yaw_deg: 223.1, pitch_deg: 6.4,
  fx_px: 573.6, fy_px: 573.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -23.763916, lat_deg: -52.0044088, height_m: 33.0, yaw_deg: 227.8, pitch_deg: 6.5,
  fx_px: 598.0, fy_px: 598.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -23.7640467, lat_deg: -52.0046701, height_m: 32.6, yaw_deg: 233.4, pitch_deg: 6.3,
  fx_px: 584.8, fy_px: 584.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -23.7642917, lat_deg: -52.0043438, height_m: 33.5, yaw_deg: 220.0, pitch_deg: 7.0,
  fx_px: 596.4, fy_px: 596.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -23.7737787, lat_deg: -52.0019397, height_m: 28.9, yaw_deg: 233.6, pitch_deg: 3.9,
  fx_px: 1329.7, fy_px: 1329.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -23.7620192, lat_deg: -52.0049037, height_m: 27.3, yaw_deg: 198.1, pitch_deg: 7.0,
  fx_px: 1678.2, fy_px: 1678.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -23.7558724, lat_deg: -52.00632, height_m: 26.4, yaw_deg: 205.0, pitch_deg: 4.5,
  fx_px: 758.4, fy_px: 758.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -23.7591246, lat_deg: -52.0054968, height_m: 23.8, yaw_deg: 201.7, pitch_deg: 6.4,
  fx_px: 644.4, fy_px: 644.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -23.7586969, lat_deg: -52.0056075, height_m: 30.2, yaw_deg: 221.4, pitch_deg: 2.8,
  fx_px: 611.9, fy_px: 611.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -23.7591151, lat_deg: -52.0055406, height_m: 11.7, yaw_deg: 194.8, pitch_deg: 7.3,
  fx_px: 639.5, fy_px: 639.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -23.7746946, lat_deg: -52.0017619, height_m: 11.9, yaw_deg: 185.5, pitch_deg: 5.3,
  fx_px: 1739.3, fy_px: 1739.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -23.7620976, lat_deg: -52.0049824, height_m: 8.7, yaw_deg: 176.2, pitch_deg: 6.4,
  fx_px: 648.4, fy_px: 648.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -23.7590147, lat_deg: -52.0054766, height_m: 21.0, yaw_deg: 226.4, pitch_deg: 1.2,
  fx_px: 497.8, fy_px: 497.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -23.7552773, lat_deg: -52.0062476, height_m: 33.3, yaw_deg: 191.5, pitch_deg: 2.6,
  fx_px: 752.9, fy_px: 752.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -23.7687601, lat_deg: -52.0030453, height_m: 17.5, yaw_deg: 169.8, pitch_deg: 7.1,
  fx_px: 1332.0, fy_px: 1332.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -23.7680876, lat_deg: -52.003357, height_m: 33.9, yaw_deg: 211.4, pitch_deg: 1.8,
  fx_px: 726.8, fy_px: 726.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -23.7620197, lat_deg: -52.0049743, height_m: 18.9, yaw_deg: 219.6, pitch_deg: 2.6,
  fx_px: 1236.5, fy_px: 1236.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -23.7604689, lat_deg: -52.0052977, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -23.7625897, lat_deg: -52.0072356, height_m: 6.4}
- {type: lidar, name: lidar_3, lon_deg: -23.7572611, lat_deg: -52.0060082, height_m: 4.9}
- {type: lidar, name: lidar_4, lon_deg: -23.762793, lat_deg: -52.0049099, height_m: 4.4}
- {type: lidar, name: lidar_5, lon_deg: -23.7565367, lat_deg: -52.0061745, height_m: 6.2}
- {type: lidar, name: lidar_6, lon_deg: -23.7563972, lat_deg: -52.0062344, height_m: 7.8}
- {type: lidar, name: lidar_7, lon_deg: -23.7590031, lat_deg: -52.0055738, height_m: 5.6}
- {type: lidar, name: lidar_8, lon_deg: -23.7587381, lat_deg: -52.0055554, height_m: 5.2}
- {type: lidar, name: lidar_9, lon_deg: -23.7586262, lat_deg: -52.0054521, height_m: 5.9}
- {type: lidar, name: lidar_10, lon_deg: -23.7589301, lat_deg: -52.0055102, height_m: 6.0}
- {type: lidar, name: lidar_11, lon_deg: -23.7636923, lat_deg: -52.0047012, height_m: 4.8}
- {type: lidar, name: lidar_12, lon_deg: -23.763476, lat_deg: -52.0048116, height_m: 4.0}
- {type: lidar, name: lidar_13, lon_deg: -23.763717, lat_deg: -52.0047068, height_m: 5.5}
- {type: lidar, name: lidar_14, lon_deg: -23.7626276, lat_deg: -52.0049179, height_m: 5.4}
