# Generated site 58 (seed 1): basin harbour, coast facing 138 deg, 27 camera(s) and 10 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-058
description: 'Generated site 58 (seed 1): basin harbour, coast facing 138 deg, 27 camera(s) and 10 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 64.8901514, lat_deg: 15.7696547}
land_file: gen-s1-058_land.geojson
domain: {lon_min_deg: 64.8805507, lat_min_deg: 15.7618512, lon_max_deg: 64.8997527, lat_max_deg: 15.7774578}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 266.3
    points:
    - [64.8862464, 15.7703269]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 64.8812399, lat_deg: 15.7679061, height_m: 31.3, yaw_deg: 167.2, pitch_deg: 6.9,
  fx_px: 1370.1, fy_px: 1370.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 64.8810183, lat_deg: 15.7679665, height_m: 30.3, yaw_deg: 170.4, pitch_deg: 6.0,
  fx_px: 1363.2, fy_px: 1363.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 64.8813294, lat_deg: 15.7683479, height_m: 32.7, yaw_deg: 164.0, pitch_deg: 7.3,
  fx_px: 1222.6, fy_px: 1222.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 64.8811974, lat_deg: 15.767911, height_m: 29.9, yaw_deg: 165.4, pitch_deg: 7.7,
  fx_px: 1474.6, fy_px: 1474.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 64.8898225, lat_deg: 15.7755242, height_m: 33.6, yaw_deg: 132.2, pitch_deg: 3.3,
  fx_px: 609.0, fy_px: 609.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 64.8900044, lat_deg: 15.7756809, height_m: 31.0, yaw_deg: 126.0, pitch_deg: 3.4,
  fx_px: 549.6, fy_px: 549.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 64.8897732, lat_deg: 15.775457, height_m: 31.7, yaw_deg: 122.2, pitch_deg: 3.8,
  fx_px: 549.1, fy_px: 549.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 64.8903856, lat_deg: 15.7759812, height_m: 26.4, yaw_deg: 150.1, pitch_deg: 1.5,
  fx_px: 500.4, fy_px: 500.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 64.8901908, lat_deg: 15.7756896, height_m: 25.3, yaw_deg: 170.3, pitch_deg: 1.4,
  fx_px: 590.1, fy_px: 590.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 64.8907305, lat_deg: 15.7762868, height_m: 28.6, yaw_deg: 135.4, pitch_deg: 3.7,
  fx_px: 2333.9, fy_px: 2333.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 64.8903598, lat_deg: 15.7765823, height_m: 26.1, yaw_deg: 136.4, pitch_deg: 4.1,
  fx_px: 2124.3, fy_px: 2124.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 64.8905704, lat_deg: 15.7762218, height_m: 30.0, yaw_deg: 126.3, pitch_deg: 4.1,
  fx_px: 2363.4, fy_px: 2363.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 64.8907079, lat_deg: 15.7764314, height_m: 27.1, yaw_deg: 136.3, pitch_deg: 3.9,
  fx_px: 2581.7, fy_px: 2581.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 64.8867685, lat_deg: 15.7728794, height_m: 8.2, yaw_deg: 141.0, pitch_deg: 3.0,
  fx_px: 453.2, fy_px: 453.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 64.8852306, lat_deg: 15.7711941, height_m: 11.5, yaw_deg: 140.5, pitch_deg: 2.8,
  fx_px: 1564.7, fy_px: 1564.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 64.8878303, lat_deg: 15.7741134, height_m: 34.1, yaw_deg: 133.7, pitch_deg: 2.0,
  fx_px: 632.7, fy_px: 632.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 64.887496, lat_deg: 15.7735187, height_m: 31.1, yaw_deg: 155.8, pitch_deg: 2.2,
  fx_px: 1272.7, fy_px: 1272.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 64.889989, lat_deg: 15.7756161, height_m: 33.8, yaw_deg: 104.0, pitch_deg: 3.3,
  fx_px: 508.5, fy_px: 508.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 64.8866076, lat_deg: 15.7727381, height_m: 20.1, yaw_deg: 155.6, pitch_deg: 4.0,
  fx_px: 2008.6, fy_px: 2008.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 64.8857481, lat_deg: 15.7723077, height_m: 9.8, yaw_deg: 145.7, pitch_deg: 7.1,
  fx_px: 637.1, fy_px: 637.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 64.885937, lat_deg: 15.7724227, height_m: 8.1, yaw_deg: 105.2, pitch_deg: 2.5,
  fx_px: 598.2, fy_px: 598.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 64.8858735, lat_deg: 15.7722662, height_m: 32.9, yaw_deg: 130.3, pitch_deg: 2.9,
  fx_px: 588.7, fy_px: 588.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 64.8906244, lat_deg: 15.7762228, height_m: 14.2, yaw_deg: 143.5, pitch_deg: 2.6,
  fx_px: 1943.7, fy_px: 1943.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 64.8835039, lat_deg: 15.7695417, height_m: 28.0, yaw_deg: 168.0, pitch_deg: 4.0,
  fx_px: 671.9, fy_px: 671.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 64.886111, lat_deg: 15.7724892, height_m: 34.8, yaw_deg: 111.0, pitch_deg: 6.7,
  fx_px: 557.7, fy_px: 557.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: 64.8860643, lat_deg: 15.7725452, height_m: 15.4, yaw_deg: 140.5, pitch_deg: 7.1,
  fx_px: 592.4, fy_px: 592.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_27, lon_deg: 64.8847076, lat_deg: 15.7707207, height_m: 14.1, yaw_deg: 153.9, pitch_deg: 2.4,
  fx_px: 1145.9, fy_px: 1145.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 64.8878173, lat_deg: 15.7695131, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: 64.8883972, lat_deg: 15.7700705, height_m: 7.5}
- {type: lidar, name: lidar_3, lon_deg: 64.8884055, lat_deg: 15.7701441, height_m: 7.5}
- {type: lidar, name: lidar_4, lon_deg: 64.8881639, lat_deg: 15.7703117, height_m: 7.3}
- {type: lidar, name: lidar_5, lon_deg: 64.8848155, lat_deg: 15.7707601, height_m: 5.2}
- {type: lidar, name: lidar_6, lon_deg: 64.8845672, lat_deg: 15.7705894, height_m: 5.9}
- {type: lidar, name: lidar_7, lon_deg: 64.8863572, lat_deg: 15.7726117, height_m: 6.4}
- {type: lidar, name: lidar_8, lon_deg: 64.8861692, lat_deg: 15.7726432, height_m: 6.5}
- {type: lidar, name: lidar_9, lon_deg: 64.8844566, lat_deg: 15.7705771, height_m: 7.2}
- {type: lidar, name: lidar_10, lon_deg: 64.8871311, lat_deg: 15.7730688, height_m: 7.0}
