# Generated site 84 (seed 1): estuary harbour, coast facing 204 deg, 22 camera(s) and 14 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-084
description: 'Generated site 84 (seed 1): estuary harbour, coast facing 204 deg, 22 camera(s) and 14 LiDAR(s) (7
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 77.2399771, lat_deg: -58.6612737}
land_file: gen-s1-084_land.geojson
domain: {lon_min_deg: 77.2179711, lat_min_deg: -58.668926, lon_max_deg: 77.2619735, lat_max_deg: -58.6536177}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 177.6
    points:
    - [77.2402292, -58.6614362]
    - [77.2779241, -58.6179476]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 77.2365976, lat_deg: -58.659094, height_m: 24.8, yaw_deg: 186.5, pitch_deg: 1.9,
  fx_px: 1186.5, fy_px: 1186.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 77.2365183, lat_deg: -58.659197, height_m: 22.5, yaw_deg: 179.8, pitch_deg: 2.3,
  fx_px: 1196.7, fy_px: 1196.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 77.2363244, lat_deg: -58.6587425, height_m: 24.5, yaw_deg: 184.2, pitch_deg: 2.9,
  fx_px: 1166.1, fy_px: 1166.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 77.249822, lat_deg: -58.6615315, height_m: 12.8, yaw_deg: 205.4, pitch_deg: 3.1,
  fx_px: 548.2, fy_px: 548.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 77.2510113, lat_deg: -58.6615899, height_m: 12.6, yaw_deg: 212.5, pitch_deg: 2.9,
  fx_px: 468.1, fy_px: 468.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 77.2502953, lat_deg: -58.6613709, height_m: 14.0, yaw_deg: 198.8, pitch_deg: 3.9,
  fx_px: 500.4, fy_px: 500.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 77.233771, lat_deg: -58.6585142, height_m: 27.2, yaw_deg: 208.1, pitch_deg: 7.7,
  fx_px: 1289.1, fy_px: 1289.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 77.2338086, lat_deg: -58.6584924, height_m: 25.9, yaw_deg: 214.9, pitch_deg: 7.4,
  fx_px: 727.9, fy_px: 727.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 77.2342232, lat_deg: -58.658143, height_m: 28.3, yaw_deg: 202.1, pitch_deg: 6.8,
  fx_px: 1263.2, fy_px: 1263.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 77.2354427, lat_deg: -58.6588678, height_m: 18.8, yaw_deg: 196.9, pitch_deg: 1.5,
  fx_px: 670.7, fy_px: 670.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 77.2351137, lat_deg: -58.6585317, height_m: 19.2, yaw_deg: 203.4, pitch_deg: 2.4,
  fx_px: 653.3, fy_px: 653.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 77.2486355, lat_deg: -58.6610775, height_m: 21.3, yaw_deg: 177.8, pitch_deg: 3.3,
  fx_px: 570.6, fy_px: 570.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 77.2377986, lat_deg: -58.659151, height_m: 20.9, yaw_deg: 189.6, pitch_deg: 3.0,
  fx_px: 1761.3, fy_px: 1761.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 77.2443478, lat_deg: -58.6598217, height_m: 11.3, yaw_deg: 207.8, pitch_deg: 4.0,
  fx_px: 518.5, fy_px: 518.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 77.251092, lat_deg: -58.6617655, height_m: 12.1, yaw_deg: 170.4, pitch_deg: 5.8,
  fx_px: 481.2, fy_px: 481.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 77.2506692, lat_deg: -58.6617419, height_m: 28.6, yaw_deg: 216.9, pitch_deg: 1.2,
  fx_px: 1317.0, fy_px: 1317.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 77.2330724, lat_deg: -58.6582714, height_m: 20.0, yaw_deg: 203.8, pitch_deg: 6.5,
  fx_px: 1999.4, fy_px: 1999.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 77.2350441, lat_deg: -58.6587693, height_m: 29.9, yaw_deg: 188.9, pitch_deg: 3.5,
  fx_px: 1652.3, fy_px: 1652.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 77.2313414, lat_deg: -58.6577392, height_m: 17.9, yaw_deg: 201.3, pitch_deg: 6.5,
  fx_px: 547.7, fy_px: 547.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 77.2439295, lat_deg: -58.6596531, height_m: 9.4, yaw_deg: 210.9, pitch_deg: 3.9,
  fx_px: 2584.8, fy_px: 2584.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 77.2322482, lat_deg: -58.6580304, height_m: 12.9, yaw_deg: 223.7, pitch_deg: 1.5,
  fx_px: 528.6, fy_px: 528.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 77.2510915, lat_deg: -58.6616919, height_m: 10.9, yaw_deg: 204.4, pitch_deg: 2.6,
  fx_px: 496.6, fy_px: 496.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 77.2410047, lat_deg: -58.6580903, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: 77.2410144, lat_deg: -58.6580286, height_m: 6.0}
- {type: lidar, name: lidar_3, lon_deg: 77.2407215, lat_deg: -58.658212, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: 77.238748, lat_deg: -58.6608606, height_m: 6.3}
- {type: lidar, name: lidar_5, lon_deg: 77.2420369, lat_deg: -58.6616356, height_m: 6.5}
- {type: lidar, name: lidar_6, lon_deg: 77.2422006, lat_deg: -58.6615598, height_m: 6.7}
- {type: lidar, name: lidar_7, lon_deg: 77.2464142, lat_deg: -58.6604122, height_m: 5.9}
- {type: lidar, name: lidar_8, lon_deg: 77.2444121, lat_deg: -58.660034, height_m: 4.4}
- {type: lidar, name: lidar_9, lon_deg: 77.2436829, lat_deg: -58.6597368, height_m: 5.6}
- {type: lidar, name: lidar_10, lon_deg: 77.2366235, lat_deg: -58.6592238, height_m: 6.8}
- {type: lidar, name: lidar_11, lon_deg: 77.2366665, lat_deg: -58.6591668, height_m: 6.6}
- {type: lidar, name: lidar_12, lon_deg: 77.2366844, lat_deg: -58.6592487, height_m: 4.5}
- {type: lidar, name: lidar_13, lon_deg: 77.2386146, lat_deg: -58.6593873, height_m: 7.7}
- {type: lidar, name: lidar_14, lon_deg: 77.2443595, lat_deg: -58.6599929, height_m: 4.6}
