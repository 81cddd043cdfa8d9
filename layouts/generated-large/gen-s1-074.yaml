# Generated site 74 (seed 1): open harbour, coast facing 318 deg, 24 camera(s) and 9 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-074
description: 'Generated site 74 (seed 1): open harbour, coast facing 318 deg, 24 camera(s) and 9 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -32.9753636, lat_deg: 31.0999968}
land_file: gen-s1-074_land.geojson
domain: {lon_min_deg: -32.9852646, lat_min_deg: 31.0901087, lon_max_deg: -32.9654606, lat_max_deg: 31.109884}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 250.7
    points:
    - [-32.9760949, 31.0967131]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -32.9740147, lat_deg: 31.0972209, height_m: 29.9, yaw_deg: 307.5, pitch_deg: 5.5,
  fx_px: 1147.0, fy_px: 1147.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -32.9739531, lat_deg: 31.0970902, height_m: 31.2, yaw_deg: 308.3, pitch_deg: 6.3,
  fx_px: 687.0, fy_px: 687.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -32.9740274, lat_deg: 31.0971335, height_m: 32.2, yaw_deg: 313.1, pitch_deg: 5.5,
  fx_px: 1292.5, fy_px: 1292.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -32.9739588, lat_deg: 31.0972732, height_m: 30.5, yaw_deg: 285.0, pitch_deg: 5.5,
  fx_px: 1359.5, fy_px: 1359.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -32.9684502, lat_deg: 31.1019427, height_m: 29.7, yaw_deg: 286.2, pitch_deg: 2.1,
  fx_px: 2308.4, fy_px: 2308.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -32.9681816, lat_deg: 31.1020106, height_m: 30.6, yaw_deg: 308.7, pitch_deg: 3.0,
  fx_px: 1879.1, fy_px: 1879.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -32.9682815, lat_deg: 31.1017686, height_m: 29.7, yaw_deg: 286.0, pitch_deg: 3.1,
  fx_px: 2269.9, fy_px: 2269.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -32.9682942, lat_deg: 31.1014799, height_m: 28.6, yaw_deg: 295.4, pitch_deg: 1.1,
  fx_px: 1897.3, fy_px: 1897.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -32.9787504, lat_deg: 31.0945033, height_m: 20.5, yaw_deg: 296.9, pitch_deg: 1.0,
  fx_px: 1444.7, fy_px: 1444.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -32.9785991, lat_deg: 31.0944153, height_m: 18.9, yaw_deg: 284.4, pitch_deg: 1.4,
  fx_px: 1541.0, fy_px: 1541.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -32.971681, lat_deg: 31.0985014, height_m: 12.6, yaw_deg: 299.2, pitch_deg: 8.0,
  fx_px: 512.4, fy_px: 512.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -32.9716588, lat_deg: 31.09864, height_m: 13.8, yaw_deg: 296.7, pitch_deg: 7.2,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -32.970596, lat_deg: 31.0998875, height_m: 20.9, yaw_deg: 328.7, pitch_deg: 6.6,
  fx_px: 565.7, fy_px: 565.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -32.9744762, lat_deg: 31.0968608, height_m: 31.5, yaw_deg: 315.2, pitch_deg: 6.2,
  fx_px: 1523.3, fy_px: 1523.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -32.9757149, lat_deg: 31.0955797, height_m: 9.6, yaw_deg: 303.1, pitch_deg: 7.6,
  fx_px: 488.1, fy_px: 488.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -32.9708995, lat_deg: 31.0993715, height_m: 31.8, yaw_deg: 330.4, pitch_deg: 6.9,
  fx_px: 2599.3, fy_px: 2599.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -32.9730844, lat_deg: 31.0976468, height_m: 18.3, yaw_deg: 288.2, pitch_deg: 3.3,
  fx_px: 2611.2, fy_px: 2611.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -32.9795752, lat_deg: 31.0938517, height_m: 24.7, yaw_deg: 311.7, pitch_deg: 7.5,
  fx_px: 712.5, fy_px: 712.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -32.9772396, lat_deg: 31.0949334, height_m: 28.6, yaw_deg: 349.3, pitch_deg: 7.4,
  fx_px: 1445.7, fy_px: 1445.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -32.9749098, lat_deg: 31.0962071, height_m: 10.7, yaw_deg: 331.4, pitch_deg: 1.4,
  fx_px: 595.2, fy_px: 595.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -32.9740848, lat_deg: 31.0971774, height_m: 30.9, yaw_deg: 288.9, pitch_deg: 3.4,
  fx_px: 568.7, fy_px: 568.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -32.9737193, lat_deg: 31.0974031, height_m: 13.2, yaw_deg: 334.6, pitch_deg: 7.9,
  fx_px: 499.5, fy_px: 499.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -32.9672903, lat_deg: 31.1028032, height_m: 16.0, yaw_deg: 287.3, pitch_deg: 4.5,
  fx_px: 1434.4, fy_px: 1434.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -32.9713495, lat_deg: 31.0987778, height_m: 27.1, yaw_deg: 322.1, pitch_deg: 5.8,
  fx_px: 1286.0, fy_px: 1286.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -32.9757964, lat_deg: 31.0956072, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: -32.9767738, lat_deg: 31.0973724, height_m: 7.8}
- {type: lidar, name: lidar_3, lon_deg: -32.9787229, lat_deg: 31.0945586, height_m: 5.7}
- {type: lidar, name: lidar_4, lon_deg: -32.9769362, lat_deg: 31.0951627, height_m: 7.5}
- {type: lidar, name: lidar_5, lon_deg: -32.9771213, lat_deg: 31.095031, height_m: 7.0}
- {type: lidar, name: lidar_6, lon_deg: -32.9769037, lat_deg: 31.0950879, height_m: 7.8}
- {type: lidar, name: lidar_7, lon_deg: -32.9769698, lat_deg: 31.0951601, height_m: 6.9}
- {type: lidar, name: lidar_8, lon_deg: -32.9777973, lat_deg: 31.0949017, height_m: 6.6}
- {type: lidar, name: lidar_9, lon_deg: -32.9769297, lat_deg: 31.0951299, height_m: 5.2}
