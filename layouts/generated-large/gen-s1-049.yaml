# Generated site 49 (seed 1): open harbour, coast facing 105 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-049
description: 'Generated site 49 (seed 1): open harbour, coast facing 105 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -88.3121506, lat_deg: 27.2030114}
land_file: gen-s1-049_land.geojson
domain: {lon_min_deg: -88.3222983, lat_min_deg: 27.1965208, lon_max_deg: -88.3020017, lat_max_deg: 27.2095012}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 211.8
    points:
    - [-88.3138569, 27.205061]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -88.3169815, lat_deg: 27.1993084, height_m: 15.7, yaw_deg: 87.2, pitch_deg: 4.4,
  fx_px: 625.7, fy_px: 625.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -88.3168483, lat_deg: 27.1995938, height_m: 17.2, yaw_deg: 88.7, pitch_deg: 4.2,
  fx_px: 729.4, fy_px: 729.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -88.3167514, lat_deg: 27.1994957, height_m: 15.6, yaw_deg: 91.6, pitch_deg: 4.4,
  fx_px: 530.9, fy_px: 530.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -88.3142921, lat_deg: 27.2068237, height_m: 10.6, yaw_deg: 111.1, pitch_deg: 4.7,
  fx_px: 1482.9, fy_px: 1482.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -88.3143483, lat_deg: 27.2069739, height_m: 10.7, yaw_deg: 110.4, pitch_deg: 5.6,
  fx_px: 1363.0, fy_px: 1363.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -88.3168666, lat_deg: 27.1993992, height_m: 9.4, yaw_deg: 131.2, pitch_deg: 6.0,
  fx_px: 2502.6, fy_px: 2502.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -88.3152655, lat_deg: 27.2038335, height_m: 23.6, yaw_deg: 88.8, pitch_deg: 2.1,
  fx_px: 2392.1, fy_px: 2392.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -88.3157464, lat_deg: 27.202346, height_m: 19.9, yaw_deg: 80.3, pitch_deg: 4.0,
  fx_px: 2330.9, fy_px: 2330.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -88.3163645, lat_deg: 27.2010875, height_m: 21.2, yaw_deg: 78.8, pitch_deg: 7.1,
  fx_px: 557.3, fy_px: 557.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -88.3154677, lat_deg: 27.203466, height_m: 33.0, yaw_deg: 90.8, pitch_deg: 2.9,
  fx_px: 456.9, fy_px: 456.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -88.3170462, lat_deg: 27.1990967, height_m: 15.8, yaw_deg: 107.5, pitch_deg: 6.2,
  fx_px: 1212.6, fy_px: 1212.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -88.3143959, lat_deg: 27.2057544, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -88.3132844, lat_deg: 27.2049208, height_m: 4.0}
- {type: lidar, name: lidar_3, lon_deg: -88.3133422, lat_deg: 27.204933, height_m: 4.4}
- {type: lidar, name: lidar_4, lon_deg: -88.3154309, lat_deg: 27.2028645, height_m: 4.2}
- {type: lidar, name: lidar_5, lon_deg: -88.3141458, lat_deg: 27.2076808, height_m: 5.3}
