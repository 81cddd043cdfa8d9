# Generated site 30 (seed 1): basin harbour, coast facing 286 deg, 23 camera(s) and 9 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-030
description: 'Generated site 30 (seed 1): basin harbour, coast facing 286 deg, 23 camera(s) and 9 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -148.259394, lat_deg: -43.0257161}
land_file: gen-s1-030_land.geojson
domain: {lon_min_deg: -148.2719099, lat_min_deg: -43.033069, lon_max_deg: -148.246881, lat_max_deg: -43.0183618}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 263.3
    points:
    - [-148.2554138, -43.0264012]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -148.2546508, lat_deg: -43.028458, height_m: 20.1, yaw_deg: 266.3, pitch_deg: 1.1,
  fx_px: 622.2, fy_px: 622.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -148.2547206, lat_deg: -43.0283077, height_m: 20.0, yaw_deg: 256.2, pitch_deg: 1.0,
  fx_px: 671.4, fy_px: 671.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -148.254104, lat_deg: -43.0286142, height_m: 21.6, yaw_deg: 263.0, pitch_deg: 1.1,
  fx_px: 560.1, fy_px: 560.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -148.2546111, lat_deg: -43.0283146, height_m: 17.9, yaw_deg: 254.5, pitch_deg: 2.0,
  fx_px: 622.3, fy_px: 622.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -148.2546901, lat_deg: -43.0283722, height_m: 27.2, yaw_deg: 270.2, pitch_deg: 3.2,
  fx_px: 745.1, fy_px: 745.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -148.2547424, lat_deg: -43.0280453, height_m: 28.6, yaw_deg: 278.6, pitch_deg: 3.4,
  fx_px: 693.3, fy_px: 693.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -148.2545945, lat_deg: -43.028224, height_m: 29.2, yaw_deg: 265.9, pitch_deg: 2.7,
  fx_px: 675.6, fy_px: 675.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -148.2545852, lat_deg: -43.0286328, height_m: 30.0, yaw_deg: 283.6, pitch_deg: 3.1,
  fx_px: 1278.3, fy_px: 1278.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -148.2548499, lat_deg: -43.0290255, height_m: 30.3, yaw_deg: 315.3, pitch_deg: 6.2,
  fx_px: 1219.1, fy_px: 1219.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -148.2548364, lat_deg: -43.0288421, height_m: 29.0, yaw_deg: 312.1, pitch_deg: 5.7,
  fx_px: 1323.6, fy_px: 1323.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -148.2548571, lat_deg: -43.0290322, height_m: 31.6, yaw_deg: 316.3, pitch_deg: 6.0,
  fx_px: 1149.4, fy_px: 1149.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -148.254641, lat_deg: -43.0290341, height_m: 27.9, yaw_deg: 316.8, pitch_deg: 6.0,
  fx_px: 1296.9, fy_px: 1296.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -148.2525294, lat_deg: -43.0216459, height_m: 26.8, yaw_deg: 297.1, pitch_deg: 7.9,
  fx_px: 1587.1, fy_px: 1587.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -148.2524367, lat_deg: -43.0218145, height_m: 8.4, yaw_deg: 320.3, pitch_deg: 4.7,
  fx_px: 1295.1, fy_px: 1295.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -148.2541437, lat_deg: -43.0269855, height_m: 28.3, yaw_deg: 316.5, pitch_deg: 1.2,
  fx_px: 720.5, fy_px: 720.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -148.2548961, lat_deg: -43.0286423, height_m: 22.5, yaw_deg: 276.9, pitch_deg: 2.6,
  fx_px: 1342.3, fy_px: 1342.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -148.255862, lat_deg: -43.0307879, height_m: 25.8, yaw_deg: 284.7, pitch_deg: 4.4,
  fx_px: 2529.1, fy_px: 2529.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -148.2529729, lat_deg: -43.0239253, height_m: 14.6, yaw_deg: 287.1, pitch_deg: 5.0,
  fx_px: 2440.6, fy_px: 2440.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -148.2526843, lat_deg: -43.0232841, height_m: 23.0, yaw_deg: 301.8, pitch_deg: 4.1,
  fx_px: 639.8, fy_px: 639.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -148.2524664, lat_deg: -43.0224953, height_m: 34.5, yaw_deg: 307.0, pitch_deg: 2.1,
  fx_px: 678.1, fy_px: 678.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -148.2550949, lat_deg: -43.0293669, height_m: 17.7, yaw_deg: 259.1, pitch_deg: 1.4,
  fx_px: 546.6, fy_px: 546.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -148.2539858, lat_deg: -43.0267089, height_m: 22.9, yaw_deg: 302.6, pitch_deg: 1.9,
  fx_px: 2063.8, fy_px: 2063.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -148.2524794, lat_deg: -43.0225786, height_m: 15.6, yaw_deg: 318.8, pitch_deg: 3.0,
  fx_px: 450.1, fy_px: 450.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -148.2574988, lat_deg: -43.0267689, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -148.2577282, lat_deg: -43.0275092, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: -148.2535813, lat_deg: -43.0249202, height_m: 4.1}
- {type: lidar, name: lidar_4, lon_deg: -148.2551387, lat_deg: -43.0293117, height_m: 5.4}
- {type: lidar, name: lidar_5, lon_deg: -148.2552764, lat_deg: -43.0295332, height_m: 6.4}
- {type: lidar, name: lidar_6, lon_deg: -148.2551957, lat_deg: -43.0295395, height_m: 5.6}
- {type: lidar, name: lidar_7, lon_deg: -148.2551836, lat_deg: -43.0295679, height_m: 5.8}
- {type: lidar, name: lidar_8, lon_deg: -148.2551813, lat_deg: -43.0294493, height_m: 6.0}
- {type: lidar, name: lidar_9, lon_deg: -148.2539372, lat_deg: -43.0266523, height_m: 7.9}
