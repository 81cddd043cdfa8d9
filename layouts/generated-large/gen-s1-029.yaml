# Generated site 29 (seed 1): basin harbour, coast facing 74 deg, 26 camera(s) and 11 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-029
description: 'Generated site 29 (seed 1): basin harbour, coast facing 74 deg, 26 camera(s) and 11 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -178.7509802, lat_deg: -15.9399205}
land_file: gen-s1-029_land.geojson
domain: {lon_min_deg: -178.7604961, lat_min_deg: -15.948111, lon_max_deg: -178.7414651, lat_max_deg: -15.9317295}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 326.8
    points:
    - [-178.7528972, -15.9389359]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -178.7532474, lat_deg: -15.942757, height_m: 28.1, yaw_deg: 71.4, pitch_deg: 3.8,
  fx_px: 2583.8, fy_px: 2583.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -178.7533711, lat_deg: -15.9429844, height_m: 25.9, yaw_deg: 53.3, pitch_deg: 2.8,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -178.7545908, lat_deg: -15.9375809, height_m: 9.5, yaw_deg: 47.5, pitch_deg: 6.4,
  fx_px: 1984.9, fy_px: 1984.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -178.7545994, lat_deg: -15.9373589, height_m: 8.0, yaw_deg: 46.3, pitch_deg: 5.7,
  fx_px: 2037.9, fy_px: 2037.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -178.7545776, lat_deg: -15.937519, height_m: 8.0, yaw_deg: 56.8, pitch_deg: 7.3,
  fx_px: 1787.3, fy_px: 1787.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -178.754589, lat_deg: -15.9377589, height_m: 9.6, yaw_deg: 39.8, pitch_deg: 6.5,
  fx_px: 1649.5, fy_px: 1649.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -178.7539663, lat_deg: -15.940774, height_m: 27.9, yaw_deg: 64.5, pitch_deg: 4.4,
  fx_px: 634.7, fy_px: 634.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -178.7539203, lat_deg: -15.9404296, height_m: 27.5, yaw_deg: 55.6, pitch_deg: 4.4,
  fx_px: 597.0, fy_px: 597.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -178.7539135, lat_deg: -15.9408597, height_m: 29.5, yaw_deg: 74.7, pitch_deg: 3.9,
  fx_px: 608.2, fy_px: 608.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -178.7545043, lat_deg: -15.9383154, height_m: 32.3, yaw_deg: 51.8, pitch_deg: 3.6,
  fx_px: 2347.1, fy_px: 2347.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -178.7544854, lat_deg: -15.9382725, height_m: 32.7, yaw_deg: 52.5, pitch_deg: 2.9,
  fx_px: 2577.3, fy_px: 2577.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -178.754584, lat_deg: -15.9385812, height_m: 21.6, yaw_deg: 90.6, pitch_deg: 3.4,
  fx_px: 2518.3, fy_px: 2518.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -178.7544801, lat_deg: -15.9384207, height_m: 20.7, yaw_deg: 81.9, pitch_deg: 3.4,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -178.7515648, lat_deg: -15.9457741, height_m: 21.7, yaw_deg: 77.2, pitch_deg: 3.9,
  fx_px: 512.0, fy_px: 512.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -178.7520995, lat_deg: -15.9444879, height_m: 17.6, yaw_deg: 92.7, pitch_deg: 5.1,
  fx_px: 2526.5, fy_px: 2526.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -178.7536847, lat_deg: -15.9414252, height_m: 11.9, yaw_deg: 100.1, pitch_deg: 1.7,
  fx_px: 620.2, fy_px: 620.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -178.7543731, lat_deg: -15.9394327, height_m: 16.8, yaw_deg: 108.4, pitch_deg: 2.8,
  fx_px: 1978.2, fy_px: 1978.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -178.7517038, lat_deg: -15.9457199, height_m: 30.1, yaw_deg: 74.9, pitch_deg: 4.8,
  fx_px: 694.4, fy_px: 694.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -178.751454, lat_deg: -15.9464856, height_m: 11.4, yaw_deg: 59.7, pitch_deg: 2.6,
  fx_px: 739.0, fy_px: 739.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -178.7543363, lat_deg: -15.9394618, height_m: 19.4, yaw_deg: 103.8, pitch_deg: 1.6,
  fx_px: 497.0, fy_px: 497.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -178.7545832, lat_deg: -15.9356814, height_m: 19.3, yaw_deg: 87.0, pitch_deg: 4.5,
  fx_px: 510.2, fy_px: 510.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -178.7531421, lat_deg: -15.9427652, height_m: 24.2, yaw_deg: 71.7, pitch_deg: 2.9,
  fx_px: 1292.7, fy_px: 1292.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -178.7534029, lat_deg: -15.9423522, height_m: 32.2, yaw_deg: 63.2, pitch_deg: 4.7,
  fx_px: 561.6, fy_px: 561.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -178.7546756, lat_deg: -15.936905, height_m: 12.4, yaw_deg: 70.8, pitch_deg: 2.7,
  fx_px: 464.3, fy_px: 464.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -178.754649, lat_deg: -15.938096, height_m: 14.7, yaw_deg: 77.4, pitch_deg: 1.5,
  fx_px: 1391.9, fy_px: 1391.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: -178.7528279, lat_deg: -15.9431721, height_m: 24.1, yaw_deg: 78.8, pitch_deg: 1.0,
  fx_px: 518.1, fy_px: 518.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -178.7516601, lat_deg: -15.9369766, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: -178.7518232, lat_deg: -15.9365487, height_m: 5.0}
- {type: lidar, name: lidar_3, lon_deg: -178.7545611, lat_deg: -15.9378239, height_m: 6.6}
- {type: lidar, name: lidar_4, lon_deg: -178.7540621, lat_deg: -15.9399476, height_m: 6.9}
- {type: lidar, name: lidar_5, lon_deg: -178.7542292, lat_deg: -15.9400076, height_m: 6.7}
- {type: lidar, name: lidar_6, lon_deg: -178.7544971, lat_deg: -15.9383721, height_m: 4.6}
- {type: lidar, name: lidar_7, lon_deg: -178.7546096, lat_deg: -15.9366564, height_m: 6.8}
- {type: lidar, name: lidar_8, lon_deg: -178.7547551, lat_deg: -15.936921, height_m: 6.4}
- {type: lidar, name: lidar_9, lon_deg: -178.7545353, lat_deg: -15.9365571, height_m: 6.2}
- {type: lidar, name: lidar_10, lon_deg: -178.7548166, lat_deg: -15.9364362, height_m: 7.2}
- {type: lidar, name: lidar_11, lon_deg: -178.7546205, lat_deg: -15.9375481, height_m: 5.0}
