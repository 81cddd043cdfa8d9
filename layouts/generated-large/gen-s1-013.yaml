# Generated site 13 (seed 1): basin harbour, coast facing 252 deg, 23 camera(s) and 16 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-013
description: 'Generated site 13 (seed 1): basin harbour, coast facing 252 deg, 23 camera(s) and 16 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 149.9524735, lat_deg: -46.6995021}
land_file: gen-s1-013_land.geojson
domain: {lon_min_deg: 149.94049, lat_min_deg: -46.7068365, lon_max_deg: 149.9644537, lat_max_deg: -46.6921664}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 297.4
    points:
    - [149.9573031, -46.7017234]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 149.9581144, lat_deg: -46.6976973, height_m: 8.9, yaw_deg: 261.9, pitch_deg: 4.8,
  fx_px: 1305.0, fy_px: 1305.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 149.9584071, lat_deg: -46.6978936, height_m: 10.6, yaw_deg: 267.6, pitch_deg: 4.2,
  fx_px: 1320.4, fy_px: 1320.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 149.9595864, lat_deg: -46.7004846, height_m: 15.6, yaw_deg: 228.3, pitch_deg: 6.6,
  fx_px: 1286.1, fy_px: 1286.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 149.9596513, lat_deg: -46.7001901, height_m: 16.9, yaw_deg: 219.9, pitch_deg: 6.0,
  fx_px: 1541.9, fy_px: 1541.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 149.9596317, lat_deg: -46.7005188, height_m: 16.0, yaw_deg: 246.3, pitch_deg: 6.0,
  fx_px: 1499.1, fy_px: 1499.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 149.9596037, lat_deg: -46.7004722, height_m: 16.8, yaw_deg: 224.9, pitch_deg: 7.0,
  fx_px: 1212.4, fy_px: 1212.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 149.9577807, lat_deg: -46.6972411, height_m: 19.9, yaw_deg: 268.8, pitch_deg: 7.7,
  fx_px: 1854.5, fy_px: 1854.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 149.9576763, lat_deg: -46.6971848, height_m: 21.8, yaw_deg: 265.4, pitch_deg: 7.2,
  fx_px: 1586.5, fy_px: 1586.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 149.95866, lat_deg: -46.6983719, height_m: 34.6, yaw_deg: 232.8, pitch_deg: 6.7,
  fx_px: 1604.2, fy_px: 1604.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 149.9586735, lat_deg: -46.6985005, height_m: 35.0, yaw_deg: 244.0, pitch_deg: 6.7,
  fx_px: 1571.4, fy_px: 1571.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 149.9591924, lat_deg: -46.6979465, height_m: 31.7, yaw_deg: 244.8, pitch_deg: 6.6,
  fx_px: 1328.9, fy_px: 1328.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 149.9591736, lat_deg: -46.6983839, height_m: 34.2, yaw_deg: 233.1, pitch_deg: 5.7,
  fx_px: 1448.5, fy_px: 1448.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 149.9563367, lat_deg: -46.6946903, height_m: 9.0, yaw_deg: 227.8, pitch_deg: 1.2,
  fx_px: 1376.9, fy_px: 1376.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 149.9591438, lat_deg: -46.6996627, height_m: 13.2, yaw_deg: 270.3, pitch_deg: 5.5,
  fx_px: 603.8, fy_px: 603.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 149.9557957, lat_deg: -46.6935109, height_m: 29.3, yaw_deg: 222.7, pitch_deg: 7.2,
  fx_px: 1248.0, fy_px: 1248.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 149.9573398, lat_deg: -46.6962243, height_m: 11.7, yaw_deg: 236.9, pitch_deg: 1.8,
  fx_px: 459.4, fy_px: 459.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 149.9558773, lat_deg: -46.6935098, height_m: 18.3, yaw_deg: 228.1, pitch_deg: 3.1,
  fx_px: 1869.8, fy_px: 1869.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 149.9568973, lat_deg: -46.6957068, height_m: 27.3, yaw_deg: 272.0, pitch_deg: 5.7,
  fx_px: 1896.5, fy_px: 1896.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 149.9573357, lat_deg: -46.6963071, height_m: 11.7, yaw_deg: 276.2, pitch_deg: 3.0,
  fx_px: 2627.1, fy_px: 2627.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 149.9604648, lat_deg: -46.7032887, height_m: 29.9, yaw_deg: 228.7, pitch_deg: 6.0,
  fx_px: 1623.4, fy_px: 1623.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 149.9589508, lat_deg: -46.699215, height_m: 30.5, yaw_deg: 245.7, pitch_deg: 6.3,
  fx_px: 2457.3, fy_px: 2457.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 149.958461, lat_deg: -46.6981582, height_m: 10.4, yaw_deg: 251.4, pitch_deg: 8.0,
  fx_px: 464.1, fy_px: 464.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 149.9599212, lat_deg: -46.7012659, height_m: 22.0, yaw_deg: 268.3, pitch_deg: 1.1,
  fx_px: 479.4, fy_px: 479.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 149.9547938, lat_deg: -46.7030102, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 149.9551145, lat_deg: -46.70359, height_m: 6.5}
- {type: lidar, name: lidar_3, lon_deg: 149.9557296, lat_deg: -46.7034094, height_m: 5.7}
- {type: lidar, name: lidar_4, lon_deg: 149.9551217, lat_deg: -46.7035851, height_m: 6.3}
- {type: lidar, name: lidar_5, lon_deg: 149.9584618, lat_deg: -46.6983319, height_m: 4.3}
- {type: lidar, name: lidar_6, lon_deg: 149.958614, lat_deg: -46.6983674, height_m: 4.0}
- {type: lidar, name: lidar_7, lon_deg: 149.9600626, lat_deg: -46.7025655, height_m: 8.0}
- {type: lidar, name: lidar_8, lon_deg: 149.9593038, lat_deg: -46.6998864, height_m: 4.2}
- {type: lidar, name: lidar_9, lon_deg: 149.9593609, lat_deg: -46.7001816, height_m: 5.7}
- {type: lidar, name: lidar_10, lon_deg: 149.9598358, lat_deg: -46.7000869, height_m: 5.2}
- {type: lidar, name: lidar_11, lon_deg: 149.9594624, lat_deg: -46.700501, height_m: 4.6}
- {type: lidar, name: lidar_12, lon_deg: 149.9593975, lat_deg: -46.7002992, height_m: 7.7}
- {type: lidar, name: lidar_13, lon_deg: 149.9595998, lat_deg: -46.7009127, height_m: 5.7}
- {type: lidar, name: lidar_14, lon_deg: 149.9597266, lat_deg: -46.7012482, height_m: 7.0}
- {type: lidar, name: lidar_15, lon_deg: 149.9592635, lat_deg: -46.6998712, height_m: 5.1}
- {type: lidar, name: lidar_16, lon_deg: 149.9600443, lat_deg: -46.7026157, height_m: 5.5}
