# Generated site 20 (seed 1): estuary harbour, coast facing 89 deg, 24 camera(s) and 12 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-020
description: 'Generated site 20 (seed 1): estuary harbour, coast facing 89 deg, 24 camera(s) and 12 LiDAR(s) (7
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -42.136774, lat_deg: 30.9204154}
land_file: gen-s1-020_land.geojson
domain: {lon_min_deg: -42.1473366, lat_min_deg: 30.9121876, lon_max_deg: -42.1262097, lat_max_deg: 30.9286423}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.0
    points:
    - [-42.1375694, 30.919177]
    - [-42.1819981, 30.9182668]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -42.1405988, lat_deg: 30.9250755, height_m: 32.7, yaw_deg: 96.4, pitch_deg: 1.1,
  fx_px: 673.2, fy_px: 673.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -42.1405043, lat_deg: 30.9249099, height_m: 30.2, yaw_deg: 112.6, pitch_deg: 1.1,
  fx_px: 687.1, fy_px: 687.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -42.139649, lat_deg: 30.9158432, height_m: 16.2, yaw_deg: 103.4, pitch_deg: 5.0,
  fx_px: 1276.9, fy_px: 1276.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -42.1397758, lat_deg: 30.9157766, height_m: 14.0, yaw_deg: 122.7, pitch_deg: 5.5,
  fx_px: 1399.1, fy_px: 1399.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -42.1404868, lat_deg: 30.9223004, height_m: 13.2, yaw_deg: 115.4, pitch_deg: 6.3,
  fx_px: 2488.3, fy_px: 2488.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -42.1404237, lat_deg: 30.922633, height_m: 14.8, yaw_deg: 121.5, pitch_deg: 6.6,
  fx_px: 2131.8, fy_px: 2131.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -42.1406, lat_deg: 30.9227294, height_m: 10.3, yaw_deg: 111.6, pitch_deg: 6.3,
  fx_px: 2376.7, fy_px: 2376.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -42.1404427, lat_deg: 30.9225626, height_m: 15.4, yaw_deg: 120.3, pitch_deg: 5.9,
  fx_px: 1978.1, fy_px: 1978.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -42.1400018, lat_deg: 30.9203683, height_m: 34.9, yaw_deg: 72.9, pitch_deg: 1.9,
  fx_px: 754.7, fy_px: 754.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -42.1399715, lat_deg: 30.9205195, height_m: 34.0, yaw_deg: 62.9, pitch_deg: 2.1,
  fx_px: 680.2, fy_px: 680.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -42.1400906, lat_deg: 30.9208222, height_m: 11.8, yaw_deg: 113.1, pitch_deg: 7.0,
  fx_px: 1384.1, fy_px: 1384.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -42.1401017, lat_deg: 30.9207832, height_m: 13.4, yaw_deg: 106.9, pitch_deg: 6.3,
  fx_px: 1159.0, fy_px: 1159.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -42.1397885, lat_deg: 30.9160156, height_m: 33.9, yaw_deg: 114.7, pitch_deg: 4.8,
  fx_px: 1522.3, fy_px: 1522.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -42.1397232, lat_deg: 30.9177666, height_m: 16.6, yaw_deg: 71.8, pitch_deg: 7.4,
  fx_px: 732.0, fy_px: 732.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -42.1396165, lat_deg: 30.9164941, height_m: 17.4, yaw_deg: 64.4, pitch_deg: 2.5,
  fx_px: 1545.2, fy_px: 1545.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -42.1397198, lat_deg: 30.9174286, height_m: 21.1, yaw_deg: 109.1, pitch_deg: 2.4,
  fx_px: 1552.2, fy_px: 1552.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -42.1396804, lat_deg: 30.9161511, height_m: 21.4, yaw_deg: 103.6, pitch_deg: 4.6,
  fx_px: 761.4, fy_px: 761.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -42.1396936, lat_deg: 30.9180655, height_m: 29.8, yaw_deg: 90.0, pitch_deg: 7.9,
  fx_px: 1933.6, fy_px: 1933.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -42.1396334, lat_deg: 30.9172113, height_m: 9.2, yaw_deg: 93.1, pitch_deg: 7.4,
  fx_px: 1454.3, fy_px: 1454.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -42.1404927, lat_deg: 30.9241911, height_m: 18.6, yaw_deg: 60.1, pitch_deg: 7.4,
  fx_px: 639.7, fy_px: 639.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -42.1405917, lat_deg: 30.9229791, height_m: 24.1, yaw_deg: 72.1, pitch_deg: 3.8,
  fx_px: 1286.5, fy_px: 1286.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -42.1406538, lat_deg: 30.9233037, height_m: 22.6, yaw_deg: 89.2, pitch_deg: 4.4,
  fx_px: 2055.6, fy_px: 2055.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -42.1395687, lat_deg: 30.916721, height_m: 26.1, yaw_deg: 73.6, pitch_deg: 7.3,
  fx_px: 1888.7, fy_px: 1888.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -42.1397013, lat_deg: 30.9150407, height_m: 24.0, yaw_deg: 66.4, pitch_deg: 4.1,
  fx_px: 2503.7, fy_px: 2503.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -42.141294, lat_deg: 30.9179376, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -42.1378397, lat_deg: 30.9202593, height_m: 7.0}
- {type: lidar, name: lidar_3, lon_deg: -42.1377802, lat_deg: 30.9180849, height_m: 7.8}
- {type: lidar, name: lidar_4, lon_deg: -42.1395725, lat_deg: 30.9168946, height_m: 4.8}
- {type: lidar, name: lidar_5, lon_deg: -42.1398962, lat_deg: 30.9168842, height_m: 4.0}
- {type: lidar, name: lidar_6, lon_deg: -42.1404273, lat_deg: 30.9226966, height_m: 6.1}
- {type: lidar, name: lidar_7, lon_deg: -42.1395587, lat_deg: 30.9164755, height_m: 4.1}
- {type: lidar, name: lidar_8, lon_deg: -42.1395594, lat_deg: 30.9164258, height_m: 4.2}
- {type: lidar, name: lidar_9, lon_deg: -42.1395973, lat_deg: 30.9177755, height_m: 4.6}
- {type: lidar, name: lidar_10, lon_deg: -42.1395503, lat_deg: 30.9180227, height_m: 4.9}
- {type: lidar, name: lidar_11, lon_deg: -42.139831, lat_deg: 30.9175255, height_m: 4.4}
- {type: lidar, name: lidar_12, lon_deg: -42.1401626, lat_deg: 30.9214103, height_m: 4.9}
