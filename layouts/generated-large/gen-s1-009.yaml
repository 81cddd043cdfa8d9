# Generated site 9 (seed 1): basin harbour, coast facing 347 deg, 18 camera(s) and 11 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-009
description: 'Generated site 9 (seed 1): basin harbour, coast facing 347 deg, 18 camera(s) and 11 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 1.976224, lat_deg: -15.7900403}
land_file: gen-s1-009_land.geojson
domain: {lon_min_deg: 1.9662198, lat_min_deg: -15.7968661, lon_max_deg: 1.9862276, lat_max_deg: -15.783214}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 273.8
    points:
    - [1.9787321, -15.7889873]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 1.9805601, lat_deg: -15.7900943, height_m: 15.0, yaw_deg: 342.5, pitch_deg: 6.7,
  fx_px: 752.1, fy_px: 752.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 1.9808663, lat_deg: -15.7904783, height_m: 17.8, yaw_deg: 336.1, pitch_deg: 6.4,
  fx_px: 1173.6, fy_px: 1173.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 1.9803443, lat_deg: -15.790063, height_m: 17.1, yaw_deg: 324.1, pitch_deg: 5.7,
  fx_px: 698.8, fy_px: 698.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 1.9803594, lat_deg: -15.7902474, height_m: 12.9, yaw_deg: 0.5, pitch_deg: 6.5,
  fx_px: 1220.1, fy_px: 1220.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 1.9806299, lat_deg: -15.7900592, height_m: 30.8, yaw_deg: 334.8, pitch_deg: 2.9,
  fx_px: 2228.2, fy_px: 2228.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 1.9807238, lat_deg: -15.7900008, height_m: 30.0, yaw_deg: 343.6, pitch_deg: 3.1,
  fx_px: 2559.4, fy_px: 2559.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 1.9755054, lat_deg: -15.7916509, height_m: 19.5, yaw_deg: 326.3, pitch_deg: 1.4,
  fx_px: 1218.9, fy_px: 1218.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 1.9756653, lat_deg: -15.7916452, height_m: 21.1, yaw_deg: 335.7, pitch_deg: 1.9,
  fx_px: 749.1, fy_px: 749.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 1.9752178, lat_deg: -15.791531, height_m: 18.0, yaw_deg: 335.1, pitch_deg: 1.1,
  fx_px: 1390.4, fy_px: 1390.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 1.9798462, lat_deg: -15.7900304, height_m: 22.3, yaw_deg: 4.2, pitch_deg: 5.1,
  fx_px: 1597.7, fy_px: 1597.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 1.9738021, lat_deg: -15.7913626, height_m: 15.9, yaw_deg: 323.0, pitch_deg: 7.5,
  fx_px: 1337.6, fy_px: 1337.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 1.9811225, lat_deg: -15.7901118, height_m: 28.8, yaw_deg: 10.3, pitch_deg: 5.5,
  fx_px: 679.0, fy_px: 679.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 1.9817672, lat_deg: -15.7902919, height_m: 12.6, yaw_deg: 3.4, pitch_deg: 7.6,
  fx_px: 561.1, fy_px: 561.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 1.973011, lat_deg: -15.7918952, height_m: 10.2, yaw_deg: 317.2, pitch_deg: 5.6,
  fx_px: 1928.1, fy_px: 1928.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 1.9782726, lat_deg: -15.791062, height_m: 9.8, yaw_deg: 324.7, pitch_deg: 2.2,
  fx_px: 2429.0, fy_px: 2429.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 1.9784835, lat_deg: -15.7909321, height_m: 10.9, yaw_deg: 329.9, pitch_deg: 3.1,
  fx_px: 549.1, fy_px: 549.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 1.9805968, lat_deg: -15.7900137, height_m: 21.2, yaw_deg: 333.1, pitch_deg: 7.1,
  fx_px: 2327.3, fy_px: 2327.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 1.9769885, lat_deg: -15.7916306, height_m: 21.6, yaw_deg: 353.5, pitch_deg: 6.5,
  fx_px: 1460.9, fy_px: 1460.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 1.9774804, lat_deg: -15.7874552, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: 1.9769917, lat_deg: -15.7876034, height_m: 7.9}
- {type: lidar, name: lidar_3, lon_deg: 1.9768804, lat_deg: -15.7915787, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: 1.9803963, lat_deg: -15.7900013, height_m: 6.0}
- {type: lidar, name: lidar_5, lon_deg: 1.9804448, lat_deg: -15.7899692, height_m: 5.4}
- {type: lidar, name: lidar_6, lon_deg: 1.9803381, lat_deg: -15.7899812, height_m: 6.8}
- {type: lidar, name: lidar_7, lon_deg: 1.979544, lat_deg: -15.7901333, height_m: 4.7}
- {type: lidar, name: lidar_8, lon_deg: 1.9777634, lat_deg: -15.7913001, height_m: 6.9}
- {type: lidar, name: lidar_9, lon_deg: 1.9779188, lat_deg: -15.7911531, height_m: 7.7}
- {type: lidar, name: lidar_10, lon_deg: 1.9813122, lat_deg: -15.7901115, height_m: 5.1}
- {type: lidar, name: lidar_11, lon_deg: 1.980975, lat_deg: -15.7902518, height_m: 4.9}
