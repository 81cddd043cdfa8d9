# Generated site 114 (seed 1): basin harbour, coast facing 95 deg, 25 camera(s) and 15 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-114
description: 'Generated site 114 (seed 1): basin harbour, coast facing 95 deg, 25 camera(s) and 15 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 7.9095925, lat_deg: -36.9653919}
land_file: gen-s1-114_land.geojson
domain: {lon_min_deg: 7.8988497, lat_min_deg: -36.9752647, lon_max_deg: 7.9203325, lat_max_deg: -36.9555181}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 236.2
    points:
    - [7.9087906, -36.9667302]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 7.9073937, lat_deg: -36.9670903, height_m: 16.8, yaw_deg: 84.0, pitch_deg: 1.3,
  fx_px: 1773.2, fy_px: 1773.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 7.9072765, lat_deg: -36.9664008, height_m: 18.3, yaw_deg: 73.0, pitch_deg: 1.0,
  fx_px: 1752.0, fy_px: 1752.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 7.9075363, lat_deg: -36.9673812, height_m: 19.0, yaw_deg: 98.3, pitch_deg: 2.1,
  fx_px: 1634.8, fy_px: 1634.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 7.9075732, lat_deg: -36.9674372, height_m: 16.9, yaw_deg: 71.7, pitch_deg: 2.1,
  fx_px: 2022.2, fy_px: 2022.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 7.9074242, lat_deg: -36.9659268, height_m: 26.4, yaw_deg: 120.6, pitch_deg: 4.1,
  fx_px: 1414.2, fy_px: 1414.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 7.9073189, lat_deg: -36.9658156, height_m: 24.2, yaw_deg: 123.1, pitch_deg: 3.4,
  fx_px: 1212.1, fy_px: 1212.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 7.9074283, lat_deg: -36.9658441, height_m: 27.4, yaw_deg: 120.2, pitch_deg: 3.7,
  fx_px: 1399.4, fy_px: 1399.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 7.9074491, lat_deg: -36.966045, height_m: 27.4, yaw_deg: 109.9, pitch_deg: 3.6,
  fx_px: 1394.8, fy_px: 1394.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 7.9073639, lat_deg: -36.9657274, height_m: 26.6, yaw_deg: 69.1, pitch_deg: 7.5,
  fx_px: 1288.6, fy_px: 1288.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 7.9074277, lat_deg: -36.9654075, height_m: 29.4, yaw_deg: 69.8, pitch_deg: 8.0,
  fx_px: 1157.6, fy_px: 1157.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 7.9073006, lat_deg: -36.9656629, height_m: 26.0, yaw_deg: 79.2, pitch_deg: 7.4,
  fx_px: 1448.4, fy_px: 1448.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 7.9074984, lat_deg: -36.9612735, height_m: 33.9, yaw_deg: 103.8, pitch_deg: 5.7,
  fx_px: 1443.0, fy_px: 1443.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 7.9083241, lat_deg: -36.9590486, height_m: 34.4, yaw_deg: 89.5, pitch_deg: 7.3,
  fx_px: 1314.8, fy_px: 1314.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 7.9069636, lat_deg: -36.9643683, height_m: 31.6, yaw_deg: 71.9, pitch_deg: 2.1,
  fx_px: 2532.0, fy_px: 2532.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 7.9075457, lat_deg: -36.967756, height_m: 27.3, yaw_deg: 75.6, pitch_deg: 6.3,
  fx_px: 1344.9, fy_px: 1344.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 7.9061608, lat_deg: -36.97151, height_m: 31.4, yaw_deg: 100.1, pitch_deg: 1.4,
  fx_px: 1361.6, fy_px: 1361.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 7.9074587, lat_deg: -36.9663594, height_m: 33.9, yaw_deg: 113.6, pitch_deg: 6.2,
  fx_px: 477.5, fy_px: 477.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 7.9072363, lat_deg: -36.9619021, height_m: 29.1, yaw_deg: 87.0, pitch_deg: 7.9,
  fx_px: 494.5, fy_px: 494.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 7.9060415, lat_deg: -36.9715685, height_m: 27.6, yaw_deg: 88.5, pitch_deg: 2.8,
  fx_px: 1921.2, fy_px: 1921.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 7.9074164, lat_deg: -36.9683717, height_m: 26.6, yaw_deg: 128.6, pitch_deg: 4.5,
  fx_px: 1384.3, fy_px: 1384.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 7.9068801, lat_deg: -36.9645842, height_m: 9.2, yaw_deg: 91.0, pitch_deg: 6.4,
  fx_px: 1318.2, fy_px: 1318.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 7.9069672, lat_deg: -36.9645719, height_m: 24.6, yaw_deg: 112.9, pitch_deg: 1.6,
  fx_px: 458.9, fy_px: 458.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 7.9070702, lat_deg: -36.9623242, height_m: 33.7, yaw_deg: 99.8, pitch_deg: 8.0,
  fx_px: 1472.6, fy_px: 1472.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 7.9081224, lat_deg: -36.9596765, height_m: 33.4, yaw_deg: 107.8, pitch_deg: 6.2,
  fx_px: 657.0, fy_px: 657.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 7.9073086, lat_deg: -36.9666814, height_m: 24.0, yaw_deg: 72.2, pitch_deg: 6.5,
  fx_px: 574.7, fy_px: 574.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 7.9105925, lat_deg: -36.9660826, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 7.9105938, lat_deg: -36.9656354, height_m: 4.3}
- {type: lidar, name: lidar_3, lon_deg: 7.910226, lat_deg: -36.9656715, height_m: 4.9}
- {type: lidar, name: lidar_4, lon_deg: 7.9105485, lat_deg: -36.9656194, height_m: 4.7}
- {type: lidar, name: lidar_5, lon_deg: 7.9070699, lat_deg: -36.9693591, height_m: 7.1}
- {type: lidar, name: lidar_6, lon_deg: 7.9069893, lat_deg: -36.9644826, height_m: 6.6}
- {type: lidar, name: lidar_7, lon_deg: 7.9070161, lat_deg: -36.9630685, height_m: 7.7}
- {type: lidar, name: lidar_8, lon_deg: 7.9072224, lat_deg: -36.9688099, height_m: 4.9}
- {type: lidar, name: lidar_9, lon_deg: 7.9074961, lat_deg: -36.9663969, height_m: 5.3}
- {type: lidar, name: lidar_10, lon_deg: 7.9072933, lat_deg: -36.9661159, height_m: 5.8}
- {type: lidar, name: lidar_11, lon_deg: 7.9069912, lat_deg: -36.9630659, height_m: 5.9}
- {type: lidar, name: lidar_12, lon_deg: 7.9074395, lat_deg: -36.9683131, height_m: 5.9}
- {type: lidar, name: lidar_13, lon_deg: 7.9074913, lat_deg: -36.9658879, height_m: 6.0}
- {type: lidar, name: lidar_14, lon_deg: 7.9071846, lat_deg: -36.9661796, height_m: 6.1}
- {type: lidar, name: lidar_15, lon_deg: 7.9071209, lat_deg: -36.9655676, height_m: 6.5}
