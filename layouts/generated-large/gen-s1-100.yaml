# Generated site 100 (seed 1): estuary harbour, coast facing 227 deg, 25 camera(s) and 11 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-100
description: 'Generated site 100 (seed 1): estuary harbour, coast facing 227 deg, 25 camera(s) and 11 LiDAR(s) (6
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -110.2669238, lat_deg: -46.3277211}
land_file: gen-s1-100_land.geojson
domain: {lon_min_deg: -110.2787633, lat_min_deg: -46.3340543, lon_max_deg: -110.2550871, lat_max_deg: -46.3213867}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 149.4
    points:
    - [-110.2632799, -46.3290554]
    - [-110.2266056, -46.3049895]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -110.2578098, lat_deg: -46.3304539, height_m: 9.1, yaw_deg: 196.0, pitch_deg: 5.8,
  fx_px: 1498.2, fy_px: 1498.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -110.2575356, lat_deg: -46.3302389, height_m: 11.2, yaw_deg: 203.9, pitch_deg: 5.2,
  fx_px: 1364.8, fy_px: 1364.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -110.2580231, lat_deg: -46.3298811, height_m: 8.0, yaw_deg: 192.3, pitch_deg: 6.8,
  fx_px: 1807.8, fy_px: 1807.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -110.2617295, lat_deg: -46.326666, height_m: 19.4, yaw_deg: 217.8, pitch_deg: 6.8,
  fx_px: 1176.4, fy_px: 1176.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -110.2619521, lat_deg: -46.3266858, height_m: 19.5, yaw_deg: 227.6, pitch_deg: 6.3,
  fx_px: 1214.7, fy_px: 1214.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -110.2613004, lat_deg: -46.3265105, height_m: 22.4, yaw_deg: 218.0, pitch_deg: 6.7,
  fx_px: 1282.0, fy_px: 1282.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -110.2617553, lat_deg: -46.3268914, height_m: 16.7, yaw_deg: 220.4, pitch_deg: 6.4,
  fx_px: 1350.3, fy_px: 1350.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -110.2593841, lat_deg: -46.3285522, height_m: 8.1, yaw_deg: 210.9, pitch_deg: 7.3,
  fx_px: 2097.5, fy_px: 2097.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -110.2593679, lat_deg: -46.3285937, height_m: 8.6, yaw_deg: 225.7, pitch_deg: 8.0,
  fx_px: 2071.7, fy_px: 2071.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -110.2589978, lat_deg: -46.3283622, height_m: 8.1, yaw_deg: 224.9, pitch_deg: 7.4,
  fx_px: 1999.3, fy_px: 1999.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -110.2698131, lat_deg: -46.3214835, height_m: 30.9, yaw_deg: 254.9, pitch_deg: 7.6,
  fx_px: 2322.7, fy_px: 2322.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -110.2698281, lat_deg: -46.3215279, height_m: 32.2, yaw_deg: 255.2, pitch_deg: 7.3,
  fx_px: 2361.9, fy_px: 2361.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -110.2576861, lat_deg: -46.3305522, height_m: 21.8, yaw_deg: 248.5, pitch_deg: 2.0,
  fx_px: 1250.8, fy_px: 1250.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -110.2692648, lat_deg: -46.3216823, height_m: 19.2, yaw_deg: 222.5, pitch_deg: 4.7,
  fx_px: 480.2, fy_px: 480.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -110.2663287, lat_deg: -46.3229733, height_m: 13.9, yaw_deg: 258.4, pitch_deg: 2.7,
  fx_px: 555.5, fy_px: 555.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -110.2628868, lat_deg: -46.3257729, height_m: 24.1, yaw_deg: 218.1, pitch_deg: 1.1,
  fx_px: 1309.6, fy_px: 1309.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -110.2659754, lat_deg: -46.3231903, height_m: 8.5, yaw_deg: 253.7, pitch_deg: 4.7,
  fx_px: 1415.7, fy_px: 1415.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -110.2660142, lat_deg: -46.323037, height_m: 10.0, yaw_deg: 253.2, pitch_deg: 6.3,
  fx_px: 2421.9, fy_px: 2421.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -110.2623597, lat_deg: -46.3262573, height_m: 12.3, yaw_deg: 229.0, pitch_deg: 2.2,
  fx_px: 1401.3, fy_px: 1401.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -110.2690236, lat_deg: -46.3218907, height_m: 24.5, yaw_deg: 260.9, pitch_deg: 2.1,
  fx_px: 2296.0, fy_px: 2296.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -110.2625094, lat_deg: -46.3262655, height_m: 31.7, yaw_deg: 233.4, pitch_deg: 7.8,
  fx_px: 1187.2, fy_px: 1187.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -110.2640849, lat_deg: -46.3247138, height_m: 14.3, yaw_deg: 260.3, pitch_deg: 3.1,
  fx_px: 627.6, fy_px: 627.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -110.2625785, lat_deg: -46.3261609, height_m: 17.2, yaw_deg: 251.9, pitch_deg: 1.7,
  fx_px: 1440.1, fy_px: 1440.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -110.2644641, lat_deg: -46.3242561, height_m: 9.6, yaw_deg: 234.7, pitch_deg: 4.5,
  fx_px: 1581.4, fy_px: 1581.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -110.2600083, lat_deg: -46.3281756, height_m: 32.4, yaw_deg: 243.3, pitch_deg: 5.5,
  fx_px: 1621.8, fy_px: 1621.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -110.262395, lat_deg: -46.329402, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -110.2603177, lat_deg: -46.3260674, height_m: 7.8}
- {type: lidar, name: lidar_3, lon_deg: -110.263731, lat_deg: -46.3284243, height_m: 7.4}
- {type: lidar, name: lidar_4, lon_deg: -110.2637755, lat_deg: -46.325133, height_m: 7.2}
- {type: lidar, name: lidar_5, lon_deg: -110.2620118, lat_deg: -46.3266618, height_m: 6.6}
- {type: lidar, name: lidar_6, lon_deg: -110.262243, lat_deg: -46.3263889, height_m: 5.8}
- {type: lidar, name: lidar_7, lon_deg: -110.2618414, lat_deg: -46.3268966, height_m: 7.0}
- {type: lidar, name: lidar_8, lon_deg: -110.2618927, lat_deg: -46.3267718, height_m: 6.6}
- {type: lidar, name: lidar_9, lon_deg: -110.2619628, lat_deg: -46.32673, height_m: 7.3}
- {type: lidar, name: lidar_10, lon_deg: -110.2630632, lat_deg: -46.325822, height_m: 7.7}
- {type: lidar, name: lidar_11, lon_deg: -110.2636406, lat_deg: -46.3252831, height_m: 8.0}
