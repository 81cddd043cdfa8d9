# Generated site 103 (seed 1): basin harbour, coast facing 72 deg, 22 camera(s) and 14 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-103
description: 'Generated site 103 (seed 1): basin harbour, coast facing 72 deg, 22 camera(s) and 14 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 168.0383062, lat_deg: 40.7660294}
land_file: gen-s1-103_land.geojson
domain: {lon_min_deg: 168.0238318, lat_min_deg: 40.7577384, lon_max_deg: 168.0527841, lat_max_deg: 40.7743186}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.4
    points:
    - [168.0349387, 40.7638038]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 168.0334601, lat_deg: 40.7622659, height_m: 17.9, yaw_deg: 39.5, pitch_deg: 1.0,
  fx_px: 513.4, fy_px: 513.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 168.0332466, lat_deg: 40.7619409, height_m: 19.8, yaw_deg: 45.4, pitch_deg: 1.0,
  fx_px: 534.9, fy_px: 534.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 168.0336669, lat_deg: 40.7607376, height_m: 29.8, yaw_deg: 71.4, pitch_deg: 1.6,
  fx_px: 541.2, fy_px: 541.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 168.0335416, lat_deg: 40.7607831, height_m: 30.6, yaw_deg: 67.9, pitch_deg: 2.4,
  fx_px: 453.8, fy_px: 453.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 168.0338435, lat_deg: 40.7604941, height_m: 30.3, yaw_deg: 78.1, pitch_deg: 1.9,
  fx_px: 620.3, fy_px: 620.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 168.0310513, lat_deg: 40.7676906, height_m: 20.7, yaw_deg: 107.0, pitch_deg: 2.2,
  fx_px: 523.8, fy_px: 523.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 168.0308905, lat_deg: 40.7676359, height_m: 20.3, yaw_deg: 106.1, pitch_deg: 1.3,
  fx_px: 569.1, fy_px: 569.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 168.0309485, lat_deg: 40.7676666, height_m: 17.8, yaw_deg: 97.3, pitch_deg: 3.2,
  fx_px: 565.5, fy_px: 565.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 168.0310804, lat_deg: 40.766778, height_m: 18.5, yaw_deg: 59.2, pitch_deg: 6.3,
  fx_px: 1891.0, fy_px: 1891.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 168.0311192, lat_deg: 40.7668642, height_m: 17.3, yaw_deg: 57.7, pitch_deg: 7.2,
  fx_px: 1944.0, fy_px: 1944.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 168.0311462, lat_deg: 40.7670526, height_m: 18.4, yaw_deg: 57.3, pitch_deg: 5.9,
  fx_px: 1650.6, fy_px: 1650.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 168.0315892, lat_deg: 40.764834, height_m: 14.1, yaw_deg: 87.2, pitch_deg: 5.7,
  fx_px: 2062.7, fy_px: 2062.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 168.0335628, lat_deg: 40.761769, height_m: 19.5, yaw_deg: 46.6, pitch_deg: 7.3,
  fx_px: 718.4, fy_px: 718.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 168.0337611, lat_deg: 40.759248, height_m: 21.8, yaw_deg: 63.4, pitch_deg: 6.2,
  fx_px: 1535.4, fy_px: 1535.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 168.030958, lat_deg: 40.7665842, height_m: 26.0, yaw_deg: 41.1, pitch_deg: 2.3,
  fx_px: 659.4, fy_px: 659.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 168.0340753, lat_deg: 40.7588549, height_m: 20.8, yaw_deg: 91.4, pitch_deg: 7.2,
  fx_px: 725.0, fy_px: 725.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 168.0338557, lat_deg: 40.7589321, height_m: 29.2, yaw_deg: 72.6, pitch_deg: 5.9,
  fx_px: 1462.9, fy_px: 1462.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 168.0299991, lat_deg: 40.7699082, height_m: 27.1, yaw_deg: 39.7, pitch_deg: 1.3,
  fx_px: 562.5, fy_px: 562.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 168.0340197, lat_deg: 40.7586776, height_m: 30.0, yaw_deg: 85.7, pitch_deg: 6.2,
  fx_px: 555.4, fy_px: 555.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 168.0292693, lat_deg: 40.7705273, height_m: 28.3, yaw_deg: 40.3, pitch_deg: 2.1,
  fx_px: 1699.6, fy_px: 1699.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 168.0309689, lat_deg: 40.7679631, height_m: 33.9, yaw_deg: 44.8, pitch_deg: 3.4,
  fx_px: 667.9, fy_px: 667.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 168.031035, lat_deg: 40.7653608, height_m: 9.2, yaw_deg: 40.1, pitch_deg: 2.6,
  fx_px: 1683.1, fy_px: 1683.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 168.0370541, lat_deg: 40.7652265, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: 168.0371156, lat_deg: 40.765168, height_m: 4.3}
- {type: lidar, name: lidar_3, lon_deg: 168.0370979, lat_deg: 40.7651579, height_m: 5.5}
- {type: lidar, name: lidar_4, lon_deg: 168.0367679, lat_deg: 40.7657879, height_m: 5.4}
- {type: lidar, name: lidar_5, lon_deg: 168.0311489, lat_deg: 40.7664614, height_m: 4.2}
- {type: lidar, name: lidar_6, lon_deg: 168.0337696, lat_deg: 40.7611854, height_m: 5.3}
- {type: lidar, name: lidar_7, lon_deg: 168.0333002, lat_deg: 40.7624058, height_m: 7.1}
- {type: lidar, name: lidar_8, lon_deg: 168.0329274, lat_deg: 40.7625716, height_m: 7.4}
- {type: lidar, name: lidar_9, lon_deg: 168.0332015, lat_deg: 40.7628243, height_m: 7.0}
- {type: lidar, name: lidar_10, lon_deg: 168.032292, lat_deg: 40.7637724, height_m: 6.4}
- {type: lidar, name: lidar_11, lon_deg: 168.0315286, lat_deg: 40.7649772, height_m: 5.6}
- {type: lidar, name: lidar_12, lon_deg: 168.031108, lat_deg: 40.7657555, height_m: 4.3}
- {type: lidar, name: lidar_13, lon_deg: 168.0311885, lat_deg: 40.7664332, height_m: 6.9}
- {type: lidar, name: lidar_14, lon_deg: 168.033623, lat_deg: 40.7620614, height_m: 8.0}
