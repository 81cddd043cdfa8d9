# Generated site 109 (seed 1): basin harbour, coast facing 358 deg, 26 camera(s) and 10 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-109
description: 'Generated site 109 (seed 1): basin harbour, coast facing 358 deg, 26 camera(s) and 10 LiDAR(s) (6
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -19.0946365, lat_deg: 20.9609427}
land_file: gen-s1-109_land.geojson
domain: {lon_min_deg: -19.1048793, lat_min_deg: 20.9544451, lon_max_deg: -19.0843928, lat_max_deg: 20.9674397}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 313.2
    points:
    - [-19.0921999, 20.9616561]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -19.0978417, lat_deg: 20.9600283, height_m: 18.3, yaw_deg: 332.9, pitch_deg: 5.9,
  fx_px: 481.6, fy_px: 481.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -19.097917, lat_deg: 20.9599595, height_m: 15.6, yaw_deg: 338.6, pitch_deg: 5.1,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -19.0981069, lat_deg: 20.9602163, height_m: 19.9, yaw_deg: 331.0, pitch_deg: 5.1,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -19.0978156, lat_deg: 20.960106, height_m: 16.5, yaw_deg: 323.9, pitch_deg: 6.4,
  fx_px: 540.5, fy_px: 540.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -19.0903461, lat_deg: 20.9602924, height_m: 18.0, yaw_deg: 6.9, pitch_deg: 1.3,
  fx_px: 632.8, fy_px: 632.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -19.0902766, lat_deg: 20.960191, height_m: 18.1, yaw_deg: 351.5, pitch_deg: 2.2,
  fx_px: 562.8, fy_px: 562.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -19.0901815, lat_deg: 20.9598573, height_m: 15.6, yaw_deg: 26.3, pitch_deg: 1.8,
  fx_px: 727.3, fy_px: 727.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -19.090606, lat_deg: 20.9599944, height_m: 17.8, yaw_deg: 353.9, pitch_deg: 2.3,
  fx_px: 665.4, fy_px: 665.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -19.0974091, lat_deg: 20.9597664, height_m: 34.6, yaw_deg: 12.4, pitch_deg: 7.0,
  fx_px: 1992.4, fy_px: 1992.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -19.0974316, lat_deg: 20.9596894, height_m: 33.9, yaw_deg: 17.8, pitch_deg: 6.1,
  fx_px: 1742.4, fy_px: 1742.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -19.0975645, lat_deg: 20.9597648, height_m: 32.3, yaw_deg: 16.6, pitch_deg: 6.8,
  fx_px: 1945.6, fy_px: 1945.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -19.0942585, lat_deg: 20.9600924, height_m: 22.3, yaw_deg: 328.9, pitch_deg: 3.7,
  fx_px: 1972.8, fy_px: 1972.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -19.0939599, lat_deg: 20.9597527, height_m: 22.6, yaw_deg: 335.4, pitch_deg: 4.1,
  fx_px: 2225.5, fy_px: 2225.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -19.0898082, lat_deg: 20.9600833, height_m: 16.9, yaw_deg: 334.5, pitch_deg: 1.6,
  fx_px: 1516.8, fy_px: 1516.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -19.0933283, lat_deg: 20.9598004, height_m: 11.0, yaw_deg: 19.0, pitch_deg: 5.4,
  fx_px: 1292.0, fy_px: 1292.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -19.0958974, lat_deg: 20.959902, height_m: 34.3, yaw_deg: 331.7, pitch_deg: 7.9,
  fx_px: 708.3, fy_px: 708.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -19.0936142, lat_deg: 20.9599422, height_m: 20.3, yaw_deg: 340.0, pitch_deg: 3.9,
  fx_px: 543.9, fy_px: 543.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -19.0939062, lat_deg: 20.9600582, height_m: 16.2, yaw_deg: 329.7, pitch_deg: 4.8,
  fx_px: 2177.0, fy_px: 2177.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -19.0916083, lat_deg: 20.9600233, height_m: 27.9, yaw_deg: 339.2, pitch_deg: 6.1,
  fx_px: 1622.8, fy_px: 1622.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -19.0928508, lat_deg: 20.9597025, height_m: 18.0, yaw_deg: 337.8, pitch_deg: 2.5,
  fx_px: 2489.3, fy_px: 2489.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -19.0906833, lat_deg: 20.9604276, height_m: 17.8, yaw_deg: 352.0, pitch_deg: 3.3,
  fx_px: 593.5, fy_px: 593.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -19.09668, lat_deg: 20.9597147, height_m: 22.2, yaw_deg: 24.2, pitch_deg: 4.7,
  fx_px: 513.9, fy_px: 513.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -19.0975449, lat_deg: 20.9599396, height_m: 16.4, yaw_deg: 21.9, pitch_deg: 7.7,
  fx_px: 686.9, fy_px: 686.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -19.0905689, lat_deg: 20.9603071, height_m: 28.4, yaw_deg: 344.4, pitch_deg: 5.8,
  fx_px: 1544.8, fy_px: 1544.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -19.0900075, lat_deg: 20.9601227, height_m: 8.3, yaw_deg: 23.4, pitch_deg: 6.6,
  fx_px: 1541.3, fy_px: 1541.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: -19.0913342, lat_deg: 20.9601983, height_m: 9.0, yaw_deg: 341.3, pitch_deg: 3.3,
  fx_px: 1786.4, fy_px: 1786.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -19.0933834, lat_deg: 20.9636784, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -19.093907, lat_deg: 20.9636236, height_m: 6.2}
- {type: lidar, name: lidar_3, lon_deg: -19.0957721, lat_deg: 20.9599967, height_m: 7.7}
- {type: lidar, name: lidar_4, lon_deg: -19.0956994, lat_deg: 20.9599989, height_m: 7.2}
- {type: lidar, name: lidar_5, lon_deg: -19.0955195, lat_deg: 20.9600969, height_m: 7.8}
- {type: lidar, name: lidar_6, lon_deg: -19.0883375, lat_deg: 20.9600704, height_m: 4.4}
- {type: lidar, name: lidar_7, lon_deg: -19.0907645, lat_deg: 20.9603999, height_m: 7.2}
- {type: lidar, name: lidar_8, lon_deg: -19.0909422, lat_deg: 20.9603195, height_m: 8.0}
- {type: lidar, name: lidar_9, lon_deg: -19.0906194, lat_deg: 20.9602242, height_m: 6.3}
- {type: lidar, name: lidar_10, lon_deg: -19.0941626, lat_deg: 20.9602292, height_m: 6.6}
