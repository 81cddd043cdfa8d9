# Generated site 40 (seed 1): open harbour, coast facing 100 deg, 22 camera(s) and 10 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-040
description: 'Generated site 40 (seed 1): open harbour, coast facing 100 deg, 22 camera(s) and 10 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 32.8386506, lat_deg: -47.3448598}
land_file: gen-s1-040_land.geojson
domain: {lon_min_deg: 32.8246976, lat_min_deg: -47.3513209, lon_max_deg: 32.8526001, lat_max_deg: -47.3383969}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 226.8
    points:
    - [32.8364541, -47.3415137]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 32.8325549, lat_deg: -47.3483843, height_m: 30.9, yaw_deg: 71.2, pitch_deg: 6.5,
  fx_px: 2623.2, fy_px: 2623.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 32.8320073, lat_deg: -47.3481778, height_m: 31.8, yaw_deg: 79.6, pitch_deg: 7.4,
  fx_px: 2145.0, fy_px: 2145.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 32.8352959, lat_deg: -47.3409366, height_m: 13.7, yaw_deg: 128.8, pitch_deg: 5.2,
  fx_px: 494.6, fy_px: 494.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 32.8352333, lat_deg: -47.3409433, height_m: 11.9, yaw_deg: 121.8, pitch_deg: 4.4,
  fx_px: 475.5, fy_px: 475.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 32.8337099, lat_deg: -47.3456388, height_m: 16.3, yaw_deg: 93.5, pitch_deg: 6.3,
  fx_px: 1472.8, fy_px: 1472.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 32.8332528, lat_deg: -47.3454073, height_m: 18.3, yaw_deg: 94.0, pitch_deg: 6.6,
  fx_px: 1306.7, fy_px: 1306.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 32.8331303, lat_deg: -47.3455027, height_m: 14.0, yaw_deg: 110.2, pitch_deg: 6.8,
  fx_px: 1462.9, fy_px: 1462.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 32.8328844, lat_deg: -47.3471632, height_m: 10.1, yaw_deg: 110.2, pitch_deg: 6.8,
  fx_px: 1148.5, fy_px: 1148.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 32.832719, lat_deg: -47.3470183, height_m: 9.2, yaw_deg: 113.6, pitch_deg: 6.4,
  fx_px: 1212.4, fy_px: 1212.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 32.835472, lat_deg: -47.3423649, height_m: 12.9, yaw_deg: 120.5, pitch_deg: 4.6,
  fx_px: 743.2, fy_px: 743.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 32.8351205, lat_deg: -47.3423646, height_m: 12.2, yaw_deg: 112.2, pitch_deg: 5.1,
  fx_px: 697.1, fy_px: 697.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 32.8333727, lat_deg: -47.3463721, height_m: 19.6, yaw_deg: 129.8, pitch_deg: 3.2,
  fx_px: 572.3, fy_px: 572.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 32.8335748, lat_deg: -47.3459846, height_m: 23.7, yaw_deg: 66.9, pitch_deg: 2.4,
  fx_px: 2579.9, fy_px: 2579.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 32.8328085, lat_deg: -47.3473005, height_m: 28.5, yaw_deg: 84.7, pitch_deg: 7.8,
  fx_px: 546.5, fy_px: 546.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 32.8353638, lat_deg: -47.3422798, height_m: 22.7, yaw_deg: 117.2, pitch_deg: 7.9,
  fx_px: 1824.0, fy_px: 1824.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 32.8351734, lat_deg: -47.3408887, height_m: 33.6, yaw_deg: 132.9, pitch_deg: 3.0,
  fx_px: 505.5, fy_px: 505.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 32.8353506, lat_deg: -47.3407371, height_m: 28.0, yaw_deg: 131.9, pitch_deg: 4.1,
  fx_px: 580.8, fy_px: 580.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 32.8324199, lat_deg: -47.3490031, height_m: 15.1, yaw_deg: 130.0, pitch_deg: 5.9,
  fx_px: 483.6, fy_px: 483.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 32.835142, lat_deg: -47.3406065, height_m: 13.6, yaw_deg: 66.2, pitch_deg: 6.2,
  fx_px: 2393.2, fy_px: 2393.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 32.8338177, lat_deg: -47.3456392, height_m: 20.0, yaw_deg: 67.2, pitch_deg: 4.4,
  fx_px: 493.2, fy_px: 493.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 32.8353095, lat_deg: -47.3410191, height_m: 24.6, yaw_deg: 73.8, pitch_deg: 8.0,
  fx_px: 1460.8, fy_px: 1460.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 32.8353963, lat_deg: -47.3404759, height_m: 11.3, yaw_deg: 84.2, pitch_deg: 7.2,
  fx_px: 2292.6, fy_px: 2292.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 32.8374165, lat_deg: -47.3416291, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 32.835482, lat_deg: -47.3424937, height_m: 6.3}
- {type: lidar, name: lidar_3, lon_deg: 32.8350702, lat_deg: -47.3436815, height_m: 5.4}
- {type: lidar, name: lidar_4, lon_deg: 32.8353292, lat_deg: -47.3409172, height_m: 6.9}
- {type: lidar, name: lidar_5, lon_deg: 32.8354622, lat_deg: -47.3401039, height_m: 7.1}
- {type: lidar, name: lidar_6, lon_deg: 32.8354901, lat_deg: -47.340001, height_m: 7.1}
- {type: lidar, name: lidar_7, lon_deg: 32.8354786, lat_deg: -47.3401804, height_m: 5.7}
- {type: lidar, name: lidar_8, lon_deg: 32.8350203, lat_deg: -47.3438271, height_m: 5.0}
- {type: lidar, name: lidar_9, lon_deg: 32.8347474, lat_deg: -47.3438907, height_m: 5.3}
- {type: lidar, name: lidar_10, lon_deg: 32.835261, lat_deg: -47.3430617, height_m: 7.0}
