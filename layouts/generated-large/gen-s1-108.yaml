# Generated site 108 (seed 1): basin harbour, coast facing 173 deg, 25 camera(s) and 15 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-108
description: 'Generated site 108 (seed 1): basin harbour, coast facing 173 deg, 25 camera(s) and 15 LiDAR(s) (6
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 92.8500733, lat_deg: 33.1329839}
land_file: gen-s1-108_land.geojson
domain: {lon_min_deg: 92.8361966, lat_min_deg: 33.1255653, lon_max_deg: 92.8639524, lat_max_deg: 33.1404009}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 286.7
    points:
    - [92.8481797, 33.1339747]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 92.8453301, lat_deg: 33.1351513, height_m: 33.3, yaw_deg: 193.1, pitch_deg: 3.6,
  fx_px: 1340.9, fy_px: 1340.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 92.8453324, lat_deg: 33.1352189, height_m: 31.1, yaw_deg: 204.0, pitch_deg: 3.1,
  fx_px: 1370.3, fy_px: 1370.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 92.8453096, lat_deg: 33.1352224, height_m: 31.5, yaw_deg: 179.2, pitch_deg: 3.4,
  fx_px: 1323.0, fy_px: 1323.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 92.8499478, lat_deg: 33.1359296, height_m: 14.5, yaw_deg: 177.3, pitch_deg: 7.6,
  fx_px: 557.9, fy_px: 557.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 92.849703, lat_deg: 33.1360818, height_m: 15.5, yaw_deg: 167.7, pitch_deg: 7.0,
  fx_px: 583.7, fy_px: 583.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 92.8497306, lat_deg: 33.1361521, height_m: 12.5, yaw_deg: 157.9, pitch_deg: 7.3,
  fx_px: 520.0, fy_px: 520.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 92.855549, lat_deg: 33.1368316, height_m: 27.2, yaw_deg: 145.7, pitch_deg: 5.7,
  fx_px: 1465.3, fy_px: 1465.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 92.8557171, lat_deg: 33.1367328, height_m: 24.7, yaw_deg: 147.9, pitch_deg: 6.6,
  fx_px: 1685.7, fy_px: 1685.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 92.8478411, lat_deg: 33.135092, height_m: 30.8, yaw_deg: 192.1, pitch_deg: 5.9,
  fx_px: 1555.6, fy_px: 1555.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 92.8474917, lat_deg: 33.1354555, height_m: 30.5, yaw_deg: 194.8, pitch_deg: 6.4,
  fx_px: 1412.0, fy_px: 1412.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 92.8477333, lat_deg: 33.1351312, height_m: 31.0, yaw_deg: 180.1, pitch_deg: 6.1,
  fx_px: 1572.8, fy_px: 1572.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 92.8481511, lat_deg: 33.1353284, height_m: 29.5, yaw_deg: 182.7, pitch_deg: 6.1,
  fx_px: 1313.6, fy_px: 1313.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 92.8547877, lat_deg: 33.136909, height_m: 22.2, yaw_deg: 191.6, pitch_deg: 1.0,
  fx_px: 2110.7, fy_px: 2110.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 92.8516534, lat_deg: 33.1359389, height_m: 17.8, yaw_deg: 186.1, pitch_deg: 6.8,
  fx_px: 481.6, fy_px: 481.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 92.8528273, lat_deg: 33.1363693, height_m: 27.9, yaw_deg: 195.9, pitch_deg: 6.7,
  fx_px: 1588.4, fy_px: 1588.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 92.8436762, lat_deg: 33.1348501, height_m: 11.2, yaw_deg: 206.7, pitch_deg: 1.8,
  fx_px: 2602.9, fy_px: 2602.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 92.8545987, lat_deg: 33.1367482, height_m: 16.4, yaw_deg: 156.5, pitch_deg: 5.8,
  fx_px: 524.5, fy_px: 524.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 92.8513774, lat_deg: 33.1359866, height_m: 19.3, yaw_deg: 198.2, pitch_deg: 3.3,
  fx_px: 717.9, fy_px: 717.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 92.8459889, lat_deg: 33.1351101, height_m: 14.5, yaw_deg: 180.9, pitch_deg: 5.9,
  fx_px: 474.1, fy_px: 474.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 92.8555897, lat_deg: 33.136762, height_m: 11.5, yaw_deg: 200.6, pitch_deg: 3.0,
  fx_px: 1465.5, fy_px: 1465.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 92.8520075, lat_deg: 33.1360249, height_m: 20.3, yaw_deg: 141.1, pitch_deg: 1.8,
  fx_px: 1790.3, fy_px: 1790.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 92.8469019, lat_deg: 33.1350608, height_m: 32.5, yaw_deg: 146.1, pitch_deg: 1.4,
  fx_px: 474.5, fy_px: 474.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 92.851312, lat_deg: 33.1360074, height_m: 14.7, yaw_deg: 161.0, pitch_deg: 3.1,
  fx_px: 1979.2, fy_px: 1979.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 92.8519163, lat_deg: 33.135977, height_m: 21.9, yaw_deg: 185.6, pitch_deg: 2.6,
  fx_px: 1594.6, fy_px: 1594.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 92.8458875, lat_deg: 33.135056, height_m: 21.6, yaw_deg: 162.2, pitch_deg: 7.1,
  fx_px: 1227.6, fy_px: 1227.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 92.849708, lat_deg: 33.1326874, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 92.8494352, lat_deg: 33.1326918, height_m: 4.7}
- {type: lidar, name: lidar_3, lon_deg: 92.8496058, lat_deg: 33.1326023, height_m: 6.5}
- {type: lidar, name: lidar_4, lon_deg: 92.8496593, lat_deg: 33.1326647, height_m: 4.5}
- {type: lidar, name: lidar_5, lon_deg: 92.85043, lat_deg: 33.1327945, height_m: 5.0}
- {type: lidar, name: lidar_6, lon_deg: 92.8485072, lat_deg: 33.1352738, height_m: 4.9}
- {type: lidar, name: lidar_7, lon_deg: 92.848321, lat_deg: 33.1357606, height_m: 5.5}
- {type: lidar, name: lidar_8, lon_deg: 92.8487883, lat_deg: 33.1354108, height_m: 5.5}
- {type: lidar, name: lidar_9, lon_deg: 92.8487954, lat_deg: 33.1354784, height_m: 5.0}
- {type: lidar, name: lidar_10, lon_deg: 92.8492048, lat_deg: 33.1355931, height_m: 7.1}
- {type: lidar, name: lidar_11, lon_deg: 92.8498982, lat_deg: 33.1358198, height_m: 7.3}
- {type: lidar, name: lidar_12, lon_deg: 92.8492692, lat_deg: 33.1356567, height_m: 4.1}
- {type: lidar, name: lidar_13, lon_deg: 92.8520824, lat_deg: 33.1360498, height_m: 4.6}
- {type: lidar, name: lidar_14, lon_deg: 92.8493168, lat_deg: 33.1356572, height_m: 7.5}
- {type: lidar, name: lidar_15, lon_deg: 92.844304, lat_deg: 33.1349915, height_m: 4.3}
