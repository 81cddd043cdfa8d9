# Generated site 107 (seed 1): open harbour, coast facing 39 deg, 16 camera(s) and 6 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-107
description: 'Generated site 107 (seed 1): open harbour, coast facing 39 deg, 16 camera(s) and 6 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 22.3411742, lat_deg: 16.9597676}
land_file: gen-s1-107_land.geojson
domain: {lon_min_deg: 22.3306699, lat_min_deg: 16.9518572, lon_max_deg: 22.3516793, lat_max_deg: 16.9676775}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 257.3
    points:
    - [22.3421953, 16.9565737]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 22.3395611, lat_deg: 16.9568117, height_m: 8.3, yaw_deg: 13.1, pitch_deg: 7.6,
  fx_px: 1515.0, fy_px: 1515.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 22.3395304, lat_deg: 16.9567246, height_m: 8.6, yaw_deg: 25.8, pitch_deg: 7.7,
  fx_px: 1594.0, fy_px: 1594.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 22.3414865, lat_deg: 16.9557054, height_m: 10.2, yaw_deg: 71.8, pitch_deg: 3.0,
  fx_px: 516.1, fy_px: 516.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 22.3415671, lat_deg: 16.9557125, height_m: 9.1, yaw_deg: 64.2, pitch_deg: 2.9,
  fx_px: 523.9, fy_px: 523.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 22.3415357, lat_deg: 16.955658, height_m: 9.8, yaw_deg: 67.0, pitch_deg: 2.7,
  fx_px: 540.1, fy_px: 540.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 22.3388874, lat_deg: 16.9573406, height_m: 23.5, yaw_deg: 24.0, pitch_deg: 8.0,
  fx_px: 487.0, fy_px: 487.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 22.3388489, lat_deg: 16.9572626, height_m: 22.9, yaw_deg: 7.0, pitch_deg: 7.8,
  fx_px: 527.9, fy_px: 527.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 22.3388293, lat_deg: 16.957434, height_m: 21.3, yaw_deg: 27.9, pitch_deg: 7.4,
  fx_px: 566.8, fy_px: 566.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 22.3419171, lat_deg: 16.9553624, height_m: 33.3, yaw_deg: 63.9, pitch_deg: 3.3,
  fx_px: 1482.3, fy_px: 1482.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 22.3407346, lat_deg: 16.9561231, height_m: 12.1, yaw_deg: 54.6, pitch_deg: 1.0,
  fx_px: 2086.1, fy_px: 2086.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 22.3449737, lat_deg: 16.9536106, height_m: 9.6, yaw_deg: 51.5, pitch_deg: 6.4,
  fx_px: 1288.1, fy_px: 1288.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 22.3342293, lat_deg: 16.9616532, height_m: 30.8, yaw_deg: 53.4, pitch_deg: 5.0,
  fx_px: 1503.3, fy_px: 1503.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 22.3402474, lat_deg: 16.9563764, height_m: 21.8, yaw_deg: 44.2, pitch_deg: 2.3,
  fx_px: 1317.9, fy_px: 1317.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 22.3424981, lat_deg: 16.9550722, height_m: 17.2, yaw_deg: 30.3, pitch_deg: 2.9,
  fx_px: 703.5, fy_px: 703.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 22.3393251, lat_deg: 16.9570123, height_m: 24.4, yaw_deg: 25.3, pitch_deg: 1.3,
  fx_px: 498.0, fy_px: 498.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 22.335728, lat_deg: 16.9601676, height_m: 11.3, yaw_deg: 37.1, pitch_deg: 4.0,
  fx_px: 2196.3, fy_px: 2196.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 22.3410642, lat_deg: 16.9560921, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 22.342812, lat_deg: 16.9573056, height_m: 5.6}
- {type: lidar, name: lidar_3, lon_deg: 22.3426525, lat_deg: 16.9551306, height_m: 7.4}
- {type: lidar, name: lidar_4, lon_deg: 22.3429891, lat_deg: 16.9549681, height_m: 4.9}
- {type: lidar, name: lidar_5, lon_deg: 22.3430118, lat_deg: 16.954981, height_m: 5.4}
- {type: lidar, name: lidar_6, lon_deg: 22.3441407, lat_deg: 16.9542478, height_m: 4.2}
