# Generated site 33 (seed 1): estuary harbour, coast facing 92 deg, 24 camera(s) and 10 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-033
description: 'Generated site 33 (seed 1): estuary harbour, coast facing 92 deg, 24 camera(s) and 10 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -58.0208632, lat_deg: 16.262415}
land_file: gen-s1-033_land.geojson
domain: {lon_min_deg: -58.0323701, lat_min_deg: 16.253908, lon_max_deg: -58.0093552, lat_max_deg: 16.2709214}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 185.0
    points:
    - [-58.0213788, 16.2655395]
    - [-58.0694925, 16.266793]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -58.0240159, lat_deg: 16.2572282, height_m: 31.3, yaw_deg: 125.8, pitch_deg: 6.3,
  fx_px: 492.1, fy_px: 492.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -58.023941, lat_deg: 16.2573123, height_m: 33.7, yaw_deg: 126.5, pitch_deg: 6.8,
  fx_px: 489.3, fy_px: 489.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -58.0238128, lat_deg: 16.2616396, height_m: 10.8, yaw_deg: 102.7, pitch_deg: 7.4,
  fx_px: 450.6, fy_px: 450.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -58.0239931, lat_deg: 16.26152, height_m: 8.1, yaw_deg: 102.7, pitch_deg: 7.7,
  fx_px: 487.2, fy_px: 487.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -58.0237299, lat_deg: 16.2617967, height_m: 8.6, yaw_deg: 107.4, pitch_deg: 7.2,
  fx_px: 492.8, fy_px: 492.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -58.0236982, lat_deg: 16.2640825, height_m: 13.2, yaw_deg: 82.5, pitch_deg: 4.7,
  fx_px: 648.3, fy_px: 648.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -58.0238157, lat_deg: 16.2641107, height_m: 14.6, yaw_deg: 70.9, pitch_deg: 5.4,
  fx_px: 570.7, fy_px: 570.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -58.0236936, lat_deg: 16.2641639, height_m: 15.9, yaw_deg: 71.4, pitch_deg: 4.8,
  fx_px: 624.2, fy_px: 624.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -58.0239024, lat_deg: 16.2562705, height_m: 24.6, yaw_deg: 64.4, pitch_deg: 2.9,
  fx_px: 2073.9, fy_px: 2073.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -58.0237034, lat_deg: 16.2561743, height_m: 27.6, yaw_deg: 62.2, pitch_deg: 3.4,
  fx_px: 2321.3, fy_px: 2321.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -58.0238576, lat_deg: 16.256387, height_m: 25.5, yaw_deg: 62.9, pitch_deg: 3.2,
  fx_px: 1698.3, fy_px: 1698.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -58.0231506, lat_deg: 16.268201, height_m: 21.8, yaw_deg: 85.6, pitch_deg: 2.0,
  fx_px: 2003.0, fy_px: 2003.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -58.0238858, lat_deg: 16.2614248, height_m: 26.5, yaw_deg: 116.1, pitch_deg: 4.7,
  fx_px: 548.2, fy_px: 548.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -58.024209, lat_deg: 16.2591549, height_m: 29.8, yaw_deg: 90.1, pitch_deg: 2.6,
  fx_px: 663.6, fy_px: 663.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -58.023824, lat_deg: 16.2623399, height_m: 13.4, yaw_deg: 125.5, pitch_deg: 6.8,
  fx_px: 2562.5, fy_px: 2562.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -58.0237101, lat_deg: 16.264183, height_m: 25.0, yaw_deg: 92.3, pitch_deg: 5.3,
  fx_px: 2107.5, fy_px: 2107.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -58.0238351, lat_deg: 16.2627487, height_m: 23.2, yaw_deg: 80.5, pitch_deg: 2.5,
  fx_px: 549.9, fy_px: 549.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -58.0239806, lat_deg: 16.2612797, height_m: 12.8, yaw_deg: 87.9, pitch_deg: 2.5,
  fx_px: 1572.8, fy_px: 1572.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -58.0239711, lat_deg: 16.2609335, height_m: 25.8, yaw_deg: 68.9, pitch_deg: 6.3,
  fx_px: 1614.7, fy_px: 1614.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -58.0238058, lat_deg: 16.2628225, height_m: 11.0, yaw_deg: 124.1, pitch_deg: 5.2,
  fx_px: 1164.3, fy_px: 1164.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -58.0240639, lat_deg: 16.2592543, height_m: 30.6, yaw_deg: 116.8, pitch_deg: 1.6,
  fx_px: 542.8, fy_px: 542.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -58.0240668, lat_deg: 16.2605345, height_m: 20.4, yaw_deg: 87.9, pitch_deg: 3.8,
  fx_px: 635.8, fy_px: 635.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -58.0240625, lat_deg: 16.2578784, height_m: 31.6, yaw_deg: 93.7, pitch_deg: 1.4,
  fx_px: 691.1, fy_px: 691.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -58.023943, lat_deg: 16.260681, height_m: 10.0, yaw_deg: 118.7, pitch_deg: 2.6,
  fx_px: 1680.0, fy_px: 1680.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -58.0215659, lat_deg: 16.266544, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -58.021622, lat_deg: 16.2645463, height_m: 6.5}
- {type: lidar, name: lidar_3, lon_deg: -58.0249117, lat_deg: 16.2645467, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: -58.0237207, lat_deg: 16.2637825, height_m: 6.4}
- {type: lidar, name: lidar_5, lon_deg: -58.0237079, lat_deg: 16.2622279, height_m: 5.9}
- {type: lidar, name: lidar_6, lon_deg: -58.0236795, lat_deg: 16.2639924, height_m: 7.0}
- {type: lidar, name: lidar_7, lon_deg: -58.0237025, lat_deg: 16.2642706, height_m: 5.9}
- {type: lidar, name: lidar_8, lon_deg: -58.0238484, lat_deg: 16.2640743, height_m: 5.3}
- {type: lidar, name: lidar_9, lon_deg: -58.023805, lat_deg: 16.264043, height_m: 6.6}
- {type: lidar, name: lidar_10, lon_deg: -58.0236843, lat_deg: 16.2640263, height_m: 5.4}
