# Generated site 76 (seed 1): open harbour, coast facing 55 deg, 21 camera(s) and 12 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-076
description: 'Generated site 76 (seed 1): open harbour, coast facing 55 deg, 21 camera(s) and 12 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 126.251051, lat_deg: -14.2841711}
land_file: gen-s1-076_land.geojson
domain: {lon_min_deg: 126.239434, lat_min_deg: -14.2923789, lon_max_deg: 126.2626673, lat_max_deg: -14.2759628}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 216.8
    points:
    - [126.2493801, -14.2844573]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 126.2507868, lat_deg: -14.2873836, height_m: 34.3, yaw_deg: 52.3, pitch_deg: 3.9,
  fx_px: 666.7, fy_px: 666.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 126.250569, lat_deg: -14.2877446, height_m: 35.0, yaw_deg: 63.0, pitch_deg: 4.3,
  fx_px: 1187.8, fy_px: 1187.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 126.2524161, lat_deg: -14.2894577, height_m: 17.6, yaw_deg: 65.5, pitch_deg: 6.3,
  fx_px: 654.4, fy_px: 654.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 126.2526863, lat_deg: -14.2898573, height_m: 14.7, yaw_deg: 82.1, pitch_deg: 5.7,
  fx_px: 663.4, fy_px: 663.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 126.2506018, lat_deg: -14.2871382, height_m: 23.4, yaw_deg: 41.4, pitch_deg: 3.7,
  fx_px: 492.5, fy_px: 492.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 126.2505946, lat_deg: -14.2872938, height_m: 25.1, yaw_deg: 21.1, pitch_deg: 3.5,
  fx_px: 448.4, fy_px: 448.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 126.2470407, lat_deg: -14.2827761, height_m: 14.7, yaw_deg: 75.2, pitch_deg: 7.9,
  fx_px: 1169.0, fy_px: 1169.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 126.2468728, lat_deg: -14.2830146, height_m: 15.3, yaw_deg: 65.2, pitch_deg: 7.5,
  fx_px: 1201.5, fy_px: 1201.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 126.2468067, lat_deg: -14.282767, height_m: 15.8, yaw_deg: 86.2, pitch_deg: 7.0,
  fx_px: 751.6, fy_px: 751.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 126.2461253, lat_deg: -14.2810251, height_m: 15.7, yaw_deg: 85.5, pitch_deg: 2.1,
  fx_px: 1815.4, fy_px: 1815.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 126.2498306, lat_deg: -14.2866284, height_m: 31.0, yaw_deg: 53.3, pitch_deg: 2.6,
  fx_px: 619.8, fy_px: 619.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 126.2512485, lat_deg: -14.2879519, height_m: 18.9, yaw_deg: 30.1, pitch_deg: 6.6,
  fx_px: 2192.3, fy_px: 2192.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 126.2507354, lat_deg: -14.2873858, height_m: 21.6, yaw_deg: 75.2, pitch_deg: 5.8,
  fx_px: 1845.2, fy_px: 1845.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 126.2453876, lat_deg: -14.2798666, height_m: 11.7, yaw_deg: 73.4, pitch_deg: 1.1,
  fx_px: 1169.6, fy_px: 1169.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 126.2477092, lat_deg: -14.2832227, height_m: 16.8, yaw_deg: 88.4, pitch_deg: 6.3,
  fx_px: 1905.2, fy_px: 1905.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 126.2474925, lat_deg: -14.2831409, height_m: 24.3, yaw_deg: 79.5, pitch_deg: 7.2,
  fx_px: 456.1, fy_px: 456.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 126.2509962, lat_deg: -14.2877427, height_m: 22.5, yaw_deg: 24.8, pitch_deg: 4.1,
  fx_px: 2024.1, fy_px: 2024.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 126.2487169, lat_deg: -14.2849375, height_m: 14.3, yaw_deg: 66.6, pitch_deg: 1.4,
  fx_px: 630.4, fy_px: 630.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 126.2462708, lat_deg: -14.2813263, height_m: 22.0, yaw_deg: 81.2, pitch_deg: 3.7,
  fx_px: 1911.4, fy_px: 1911.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 126.2458938, lat_deg: -14.2802468, height_m: 10.6, yaw_deg: 77.4, pitch_deg: 7.0,
  fx_px: 1417.9, fy_px: 1417.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 126.2464318, lat_deg: -14.2814818, height_m: 34.4, yaw_deg: 82.7, pitch_deg: 1.6,
  fx_px: 746.6, fy_px: 746.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 126.2498638, lat_deg: -14.2841254, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 126.2484778, lat_deg: -14.2844134, height_m: 7.0}
- {type: lidar, name: lidar_3, lon_deg: 126.2487882, lat_deg: -14.2847815, height_m: 7.5}
- {type: lidar, name: lidar_4, lon_deg: 126.2487374, lat_deg: -14.2848292, height_m: 6.7}
- {type: lidar, name: lidar_5, lon_deg: 126.2496592, lat_deg: -14.285905, height_m: 7.3}
- {type: lidar, name: lidar_6, lon_deg: 126.247841, lat_deg: -14.2836625, height_m: 6.4}
- {type: lidar, name: lidar_7, lon_deg: 126.2502324, lat_deg: -14.28678, height_m: 5.4}
- {type: lidar, name: lidar_8, lon_deg: 126.2501358, lat_deg: -14.2868627, height_m: 6.2}
- {type: lidar, name: lidar_9, lon_deg: 126.2469406, lat_deg: -14.2824978, height_m: 5.4}
- {type: lidar, name: lidar_10, lon_deg: 126.2470355, lat_deg: -14.2826062, height_m: 5.6}
- {type: lidar, name: lidar_11, lon_deg: 126.2477795, lat_deg: -14.283583, height_m: 7.3}
- {type: lidar, name: lidar_12, lon_deg: 126.2492842, lat_deg: -14.2854237, height_m: 7.3}
