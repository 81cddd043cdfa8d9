# Generated site 77 (seed 1): basin harbour, coast facing 313 deg, 17 camera(s) and 9 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-077
description: 'Generated site 77 (seed 1): basin harbour, coast facing 313 deg, 17 camera(s) and 9 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -8.0168612, lat_deg: -20.6580416}
land_file: gen-s1-077_land.geojson
domain: {lon_min_deg: -8.0287588, lat_min_deg: -20.6667355, lon_max_deg: -8.0049649, lat_max_deg: -20.6493469}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 333.6
    points:
    - [-8.0175363, -20.6588503]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -8.0160341, lat_deg: -20.6599573, height_m: 16.6, yaw_deg: 340.7, pitch_deg: 3.5,
  fx_px: 1742.0, fy_px: 1742.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -8.0164061, lat_deg: -20.6601262, height_m: 18.2, yaw_deg: 333.6, pitch_deg: 3.8,
  fx_px: 1854.5, fy_px: 1854.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -8.0144859, lat_deg: -20.6593161, height_m: 30.3, yaw_deg: 290.9, pitch_deg: 2.7,
  fx_px: 1151.5, fy_px: 1151.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -8.014422, lat_deg: -20.65938, height_m: 31.1, yaw_deg: 308.2, pitch_deg: 1.8,
  fx_px: 1274.7, fy_px: 1274.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -8.0142781, lat_deg: -20.6597375, height_m: 29.0, yaw_deg: 306.3, pitch_deg: 3.3,
  fx_px: 697.3, fy_px: 697.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -8.0135001, lat_deg: -20.6579474, height_m: 30.6, yaw_deg: 317.7, pitch_deg: 1.7,
  fx_px: 1383.2, fy_px: 1383.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -8.0130824, lat_deg: -20.6582596, height_m: 28.9, yaw_deg: 313.1, pitch_deg: 2.6,
  fx_px: 1631.8, fy_px: 1631.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -8.0119029, lat_deg: -20.6562246, height_m: 17.7, yaw_deg: 292.6, pitch_deg: 6.6,
  fx_px: 1663.1, fy_px: 1663.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -8.0102067, lat_deg: -20.6545447, height_m: 23.9, yaw_deg: 320.3, pitch_deg: 7.5,
  fx_px: 1894.6, fy_px: 1894.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -8.0148495, lat_deg: -20.6597087, height_m: 23.2, yaw_deg: 289.1, pitch_deg: 6.6,
  fx_px: 489.2, fy_px: 489.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -8.0147119, lat_deg: -20.659519, height_m: 28.3, yaw_deg: 340.0, pitch_deg: 4.9,
  fx_px: 1365.4, fy_px: 1365.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -8.0111342, lat_deg: -20.6557608, height_m: 8.8, yaw_deg: 295.9, pitch_deg: 3.4,
  fx_px: 1626.7, fy_px: 1626.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -8.0215474, lat_deg: -20.6651199, height_m: 32.9, yaw_deg: 321.6, pitch_deg: 5.4,
  fx_px: 510.8, fy_px: 510.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -8.0098037, lat_deg: -20.6539336, height_m: 26.5, yaw_deg: 320.3, pitch_deg: 4.0,
  fx_px: 737.9, fy_px: 737.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -8.017604, lat_deg: -20.6622368, height_m: 17.0, yaw_deg: 306.7, pitch_deg: 6.2,
  fx_px: 1465.7, fy_px: 1465.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -8.0108921, lat_deg: -20.6556416, height_m: 21.3, yaw_deg: 319.9, pitch_deg: 6.6,
  fx_px: 705.4, fy_px: 705.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -8.0132784, lat_deg: -20.6577023, height_m: 9.3, yaw_deg: 326.8, pitch_deg: 4.5,
  fx_px: 455.0, fy_px: 455.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -8.0204072, lat_deg: -20.6588134, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: -8.0198724, lat_deg: -20.6582226, height_m: 5.0}
- {type: lidar, name: lidar_3, lon_deg: -8.014029, lat_deg: -20.6587489, height_m: 6.2}
- {type: lidar, name: lidar_4, lon_deg: -8.0139411, lat_deg: -20.6586233, height_m: 4.8}
- {type: lidar, name: lidar_5, lon_deg: -8.0139311, lat_deg: -20.6585567, height_m: 4.2}
- {type: lidar, name: lidar_6, lon_deg: -8.0142292, lat_deg: -20.6589027, height_m: 6.3}
- {type: lidar, name: lidar_7, lon_deg: -8.0175416, lat_deg: -20.6613731, height_m: 6.0}
- {type: lidar, name: lidar_8, lon_deg: -8.0145154, lat_deg: -20.6593365, height_m: 6.2}
- {type: lidar, name: lidar_9, lon_deg: -8.0145236, lat_deg: -20.6592169, height_m: 5.3}
