# Generated site 88 (seed 1): basin harbour, coast facing 113 deg, 17 camera(s) and 10 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-088
description: 'Generated site 88 (seed 1): basin harbour, coast facing 113 deg, 17 camera(s) and 10 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 89.2054874, lat_deg: -20.0046527}
land_file: gen-s1-088_land.geojson
domain: {lon_min_deg: 89.1948624, lat_min_deg: -20.0114829, lon_max_deg: 89.2161114, lat_max_deg: -19.9978218}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 232.6
    points:
    - [89.2050245, -20.0044692]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 89.2040839, lat_deg: -20.0037677, height_m: 21.1, yaw_deg: 137.9, pitch_deg: 5.2,
  fx_px: 676.4, fy_px: 676.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 89.2042537, lat_deg: -20.0038395, height_m: 20.3, yaw_deg: 142.2, pitch_deg: 5.2,
  fx_px: 641.7, fy_px: 641.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 89.2041405, lat_deg: -20.0036783, height_m: 23.5, yaw_deg: 145.3, pitch_deg: 4.9,
  fx_px: 696.5, fy_px: 696.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 89.2040541, lat_deg: -20.0038756, height_m: 22.7, yaw_deg: 143.8, pitch_deg: 6.0,
  fx_px: 705.4, fy_px: 705.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 89.2053953, lat_deg: -19.9991049, height_m: 31.2, yaw_deg: 134.1, pitch_deg: 3.4,
  fx_px: 585.2, fy_px: 585.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 89.2053399, lat_deg: -19.9988822, height_m: 29.9, yaw_deg: 143.3, pitch_deg: 4.3,
  fx_px: 491.1, fy_px: 491.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 89.2052935, lat_deg: -19.9987375, height_m: 30.1, yaw_deg: 133.4, pitch_deg: 2.8,
  fx_px: 584.0, fy_px: 584.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 89.2049253, lat_deg: -20.0010323, height_m: 16.0, yaw_deg: 118.4, pitch_deg: 4.8,
  fx_px: 2296.3, fy_px: 2296.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 89.2020983, lat_deg: -20.0067416, height_m: 18.1, yaw_deg: 139.5, pitch_deg: 1.8,
  fx_px: 504.7, fy_px: 504.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 89.2052878, lat_deg: -19.9993262, height_m: 22.8, yaw_deg: 123.7, pitch_deg: 3.2,
  fx_px: 2254.2, fy_px: 2254.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 89.2055495, lat_deg: -19.9987896, height_m: 33.8, yaw_deg: 108.2, pitch_deg: 5.6,
  fx_px: 715.0, fy_px: 715.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 89.204906, lat_deg: -20.0018314, height_m: 14.5, yaw_deg: 108.4, pitch_deg: 3.3,
  fx_px: 2095.5, fy_px: 2095.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 89.2022224, lat_deg: -20.0064504, height_m: 24.8, yaw_deg: 115.0, pitch_deg: 3.6,
  fx_px: 540.5, fy_px: 540.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 89.2037435, lat_deg: -20.0041482, height_m: 30.3, yaw_deg: 100.9, pitch_deg: 3.2,
  fx_px: 1177.1, fy_px: 1177.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 89.2048716, lat_deg: -20.0009295, height_m: 9.7, yaw_deg: 131.8, pitch_deg: 4.4,
  fx_px: 1953.5, fy_px: 1953.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 89.2048282, lat_deg: -20.0006435, height_m: 31.1, yaw_deg: 93.5, pitch_deg: 6.9,
  fx_px: 472.2, fy_px: 472.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 89.2025944, lat_deg: -20.0050364, height_m: 28.8, yaw_deg: 133.0, pitch_deg: 1.8,
  fx_px: 1698.9, fy_px: 1698.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 89.2065632, lat_deg: -20.0046451, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 89.206836, lat_deg: -20.0039351, height_m: 4.3}
- {type: lidar, name: lidar_3, lon_deg: 89.202282, lat_deg: -20.0063899, height_m: 5.3}
- {type: lidar, name: lidar_4, lon_deg: 89.2022236, lat_deg: -20.0064371, height_m: 5.1}
- {type: lidar, name: lidar_5, lon_deg: 89.2022374, lat_deg: -20.0063028, height_m: 5.1}
- {type: lidar, name: lidar_6, lon_deg: 89.202724, lat_deg: -20.0051172, height_m: 7.5}
- {type: lidar, name: lidar_7, lon_deg: 89.202637, lat_deg: -20.0052617, height_m: 6.7}
- {type: lidar, name: lidar_8, lon_deg: 89.2035283, lat_deg: -20.0045374, height_m: 7.6}
- {type: lidar, name: lidar_9, lon_deg: 89.2049004, lat_deg: -20.0022593, height_m: 7.0}
- {type: lidar, name: lidar_10, lon_deg: 89.2021374, lat_deg: -20.0069167, height_m: 5.1}
