# Generated site 3 (seed 1): open harbour, coast facing 262 deg, 18 camera(s) and 10 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-003
description: 'Generated site 3 (seed 1): open harbour, coast facing 262 deg, 18 camera(s) and 10 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -157.8929924, lat_deg: 59.4096633}
land_file: gen-s1-003_land.geojson
domain: {lon_min_deg: -157.911682, lat_min_deg: 59.4004541, lon_max_deg: -157.8742927, lat_max_deg: 59.4188699}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 265.7
    points:
    - [-157.8864689, 59.4064508]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -157.8833232, lat_deg: 59.4040092, height_m: 20.4, yaw_deg: 249.9, pitch_deg: 5.3,
  fx_px: 1317.8, fy_px: 1317.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -157.8827111, lat_deg: 59.4038008, height_m: 22.8, yaw_deg: 257.4, pitch_deg: 5.3,
  fx_px: 1533.2, fy_px: 1533.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -157.8835113, lat_deg: 59.4041582, height_m: 26.3, yaw_deg: 255.1, pitch_deg: 2.2,
  fx_px: 1306.8, fy_px: 1306.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -157.88328, lat_deg: 59.4042112, height_m: 29.2, yaw_deg: 259.8, pitch_deg: 3.0,
  fx_px: 1215.2, fy_px: 1215.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -157.8835351, lat_deg: 59.4041947, height_m: 26.8, yaw_deg: 256.7, pitch_deg: 3.1,
  fx_px: 742.2, fy_px: 742.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -157.8829154, lat_deg: 59.4042029, height_m: 26.3, yaw_deg: 262.6, pitch_deg: 2.1,
  fx_px: 1223.2, fy_px: 1223.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -157.8836538, lat_deg: 59.4057443, height_m: 24.2, yaw_deg: 289.8, pitch_deg: 2.3,
  fx_px: 1624.0, fy_px: 1624.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -157.8834765, lat_deg: 59.4061715, height_m: 24.9, yaw_deg: 285.4, pitch_deg: 2.3,
  fx_px: 1697.0, fy_px: 1697.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -157.8832758, lat_deg: 59.405511, height_m: 24.1, yaw_deg: 292.6, pitch_deg: 2.5,
  fx_px: 1810.7, fy_px: 1810.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -157.8849968, lat_deg: 59.4097153, height_m: 28.2, yaw_deg: 253.1, pitch_deg: 7.0,
  fx_px: 2337.8, fy_px: 2337.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -157.8836444, lat_deg: 59.4048783, height_m: 8.9, yaw_deg: 264.4, pitch_deg: 7.7,
  fx_px: 677.6, fy_px: 677.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -157.8851193, lat_deg: 59.4090199, height_m: 11.0, yaw_deg: 287.5, pitch_deg: 5.3,
  fx_px: 559.9, fy_px: 559.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -157.8871662, lat_deg: 59.4170094, height_m: 18.3, yaw_deg: 260.4, pitch_deg: 6.5,
  fx_px: 2267.7, fy_px: 2267.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -157.8843165, lat_deg: 59.4070893, height_m: 14.8, yaw_deg: 290.3, pitch_deg: 3.2,
  fx_px: 456.0, fy_px: 456.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -157.8855808, lat_deg: 59.4122433, height_m: 25.3, yaw_deg: 291.1, pitch_deg: 4.5,
  fx_px: 505.1, fy_px: 505.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -157.885848, lat_deg: 59.4132693, height_m: 22.0, yaw_deg: 235.1, pitch_deg: 7.8,
  fx_px: 1258.1, fy_px: 1258.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -157.8857071, lat_deg: 59.4126504, height_m: 34.2, yaw_deg: 279.1, pitch_deg: 1.7,
  fx_px: 750.7, fy_px: 750.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -157.8864962, lat_deg: 59.415653, height_m: 10.3, yaw_deg: 241.5, pitch_deg: 1.2,
  fx_px: 1273.6, fy_px: 1273.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -157.8841288, lat_deg: 59.4060766, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -157.8884335, lat_deg: 59.4063083, height_m: 6.3}
- {type: lidar, name: lidar_3, lon_deg: -157.8842157, lat_deg: 59.4062357, height_m: 4.7}
- {type: lidar, name: lidar_4, lon_deg: -157.8839804, lat_deg: 59.4061058, height_m: 5.3}
- {type: lidar, name: lidar_5, lon_deg: -157.8848566, lat_deg: 59.4076482, height_m: 5.8}
- {type: lidar, name: lidar_6, lon_deg: -157.8842814, lat_deg: 59.4064745, height_m: 4.4}
- {type: lidar, name: lidar_7, lon_deg: -157.8841044, lat_deg: 59.4060457, height_m: 4.0}
- {type: lidar, name: lidar_8, lon_deg: -157.8839838, lat_deg: 59.4062359, height_m: 4.0}
- {type: lidar, name: lidar_9, lon_deg: -157.8834705, lat_deg: 59.4032328, height_m: 6.8}
- {type: lidar, name: lidar_10, lon_deg: -157.8848497, lat_deg: 59.4077532, height_m: 7.1}
