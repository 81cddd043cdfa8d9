# Generated site 92 (seed 1): basin harbour, coast facing 13 deg, 23 camera(s) and 9 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-092
description: 'Generated site 92 (seed 1): basin harbour, coast facing 13 deg, 23 camera(s) and 9 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -11.5089523, lat_deg: -20.3417958}
land_file: gen-s1-092_land.geojson
domain: {lon_min_deg: -11.5206331, lat_min_deg: -20.3510688, lon_max_deg: -11.4972728, lat_max_deg: -20.3325221}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 242.8
    points:
    - [-11.5096941, -20.3425371]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -11.509162, lat_deg: -20.343951, height_m: 23.0, yaw_deg: 38.4, pitch_deg: 3.9,
  fx_px: 488.5, fy_px: 488.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -11.5092224, lat_deg: -20.3438494, height_m: 22.0, yaw_deg: 39.2, pitch_deg: 3.4,
  fx_px: 572.3, fy_px: 572.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -11.5092654, lat_deg: -20.3438809, height_m: 22.7, yaw_deg: 41.5, pitch_deg: 4.7,
  fx_px: 491.1, fy_px: 491.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -11.5087623, lat_deg: -20.344034, height_m: 24.5, yaw_deg: 44.9, pitch_deg: 3.7,
  fx_px: 476.2, fy_px: 476.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -11.5139528, lat_deg: -20.3422173, height_m: 18.0, yaw_deg: 344.2, pitch_deg: 7.1,
  fx_px: 1952.4, fy_px: 1952.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -11.5144584, lat_deg: -20.342211, height_m: 15.4, yaw_deg: 350.1, pitch_deg: 6.5,
  fx_px: 2402.8, fy_px: 2402.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -11.5141196, lat_deg: -20.3421535, height_m: 20.7, yaw_deg: 356.8, pitch_deg: 6.4,
  fx_px: 2238.4, fy_px: 2238.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -11.5138356, lat_deg: -20.3425163, height_m: 15.7, yaw_deg: 356.2, pitch_deg: 7.7,
  fx_px: 2426.0, fy_px: 2426.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -11.513069, lat_deg: -20.3422866, height_m: 34.7, yaw_deg: 45.8, pitch_deg: 4.7,
  fx_px: 639.1, fy_px: 639.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -11.5128482, lat_deg: -20.3425352, height_m: 35.0, yaw_deg: 43.2, pitch_deg: 4.5,
  fx_px: 690.1, fy_px: 690.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -11.5165361, lat_deg: -20.3422554, height_m: 21.7, yaw_deg: 18.8, pitch_deg: 3.8,
  fx_px: 2386.2, fy_px: 2386.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -11.5162496, lat_deg: -20.3424588, height_m: 19.5, yaw_deg: 13.2, pitch_deg: 4.4,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -11.5044089, lat_deg: -20.3445658, height_m: 34.8, yaw_deg: 30.1, pitch_deg: 2.9,
  fx_px: 1472.0, fy_px: 1472.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -11.5129479, lat_deg: -20.3424215, height_m: 33.5, yaw_deg: 33.4, pitch_deg: 1.1,
  fx_px: 2237.7, fy_px: 2237.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -11.5124942, lat_deg: -20.3423746, height_m: 32.2, yaw_deg: 12.1, pitch_deg: 7.5,
  fx_px: 1651.0, fy_px: 1651.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -11.5164161, lat_deg: -20.3422229, height_m: 25.2, yaw_deg: 341.9, pitch_deg: 7.9,
  fx_px: 1228.1, fy_px: 1228.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -11.512486, lat_deg: -20.3423923, height_m: 11.2, yaw_deg: 5.7, pitch_deg: 7.3,
  fx_px: 1267.8, fy_px: 1267.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -11.5026405, lat_deg: -20.3444547, height_m: 27.9, yaw_deg: 350.8, pitch_deg: 2.2,
  fx_px: 1493.4, fy_px: 1493.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -11.5143928, lat_deg: -20.342108, height_m: 13.7, yaw_deg: 45.5, pitch_deg: 4.8,
  fx_px: 510.5, fy_px: 510.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -11.5070908, lat_deg: -20.3445489, height_m: 16.5, yaw_deg: 11.7, pitch_deg: 2.3,
  fx_px: 1147.5, fy_px: 1147.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -11.5048897, lat_deg: -20.3444986, height_m: 8.8, yaw_deg: 0.7, pitch_deg: 5.2,
  fx_px: 1540.3, fy_px: 1540.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -11.5024102, lat_deg: -20.3445054, height_m: 32.7, yaw_deg: 357.6, pitch_deg: 4.2,
  fx_px: 573.5, fy_px: 573.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -11.5033282, lat_deg: -20.3445318, height_m: 14.6, yaw_deg: 17.8, pitch_deg: 3.3,
  fx_px: 606.6, fy_px: 606.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -11.5101407, lat_deg: -20.3411087, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: -11.5107971, lat_deg: -20.3410018, height_m: 6.2}
- {type: lidar, name: lidar_3, lon_deg: -11.5121628, lat_deg: -20.3424029, height_m: 4.5}
- {type: lidar, name: lidar_4, lon_deg: -11.5078208, lat_deg: -20.3442797, height_m: 4.8}
- {type: lidar, name: lidar_5, lon_deg: -11.5080631, lat_deg: -20.344178, height_m: 4.9}
- {type: lidar, name: lidar_6, lon_deg: -11.5079532, lat_deg: -20.3445203, height_m: 5.7}
- {type: lidar, name: lidar_7, lon_deg: -11.5096423, lat_deg: -20.3436076, height_m: 7.2}
- {type: lidar, name: lidar_8, lon_deg: -11.5096235, lat_deg: -20.3440514, height_m: 7.3}
- {type: lidar, name: lidar_9, lon_deg: -11.5104146, lat_deg: -20.3432581, height_m: 5.7}
