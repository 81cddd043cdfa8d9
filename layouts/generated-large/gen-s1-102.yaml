# Generated site 102 (seed 1): basin harbour, coast facing 336 deg, 13 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-102
description: 'Generated site 102 (seed 1): basin harbour, coast facing 336 deg, 13 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 15.5564988, lat_deg: -3.7874777}
land_file: gen-s1-102_land.geojson
domain: {lon_min_deg: 15.5474978, lat_min_deg: -3.7951703, lon_max_deg: 15.5654997, lat_max_deg: -3.779785}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 266.7
    points:
    - [15.5535666, -3.7894827]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 15.5619821, lat_deg: -3.78695, height_m: 32.1, yaw_deg: 329.2, pitch_deg: 4.3,
  fx_px: 1590.2, fy_px: 1590.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 15.5616624, lat_deg: -3.787535, height_m: 30.8, yaw_deg: 332.5, pitch_deg: 4.4,
  fx_px: 1555.8, fy_px: 1555.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 15.5619528, lat_deg: -3.7868942, height_m: 30.5, yaw_deg: 347.4, pitch_deg: 5.2,
  fx_px: 1914.9, fy_px: 1914.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 15.5621707, lat_deg: -3.7870878, height_m: 31.6, yaw_deg: 335.3, pitch_deg: 4.3,
  fx_px: 1707.6, fy_px: 1707.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 15.557579, lat_deg: -3.7886501, height_m: 29.4, yaw_deg: 329.3, pitch_deg: 1.2,
  fx_px: 1458.2, fy_px: 1458.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 15.5575076, lat_deg: -3.7885368, height_m: 31.4, yaw_deg: 325.4, pitch_deg: 1.0,
  fx_px: 1585.7, fy_px: 1585.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 15.5530463, lat_deg: -3.7909058, height_m: 9.9, yaw_deg: 306.7, pitch_deg: 2.8,
  fx_px: 1933.3, fy_px: 1933.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 15.5530462, lat_deg: -3.7909839, height_m: 29.7, yaw_deg: 3.7, pitch_deg: 6.5,
  fx_px: 601.9, fy_px: 601.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 15.5571473, lat_deg: -3.7890101, height_m: 32.6, yaw_deg: 4.7, pitch_deg: 4.7,
  fx_px: 2344.1, fy_px: 2344.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 15.5625855, lat_deg: -3.7866881, height_m: 29.9, yaw_deg: 328.7, pitch_deg: 7.8,
  fx_px: 754.7, fy_px: 754.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 15.556689, lat_deg: -3.7891767, height_m: 10.8, yaw_deg: 8.9, pitch_deg: 1.4,
  fx_px: 1245.1, fy_px: 1245.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 15.558296, lat_deg: -3.7882349, height_m: 24.3, yaw_deg: 336.2, pitch_deg: 4.2,
  fx_px: 1548.9, fy_px: 1548.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 15.5566675, lat_deg: -3.7891844, height_m: 10.7, yaw_deg: 320.7, pitch_deg: 6.1,
  fx_px: 1361.1, fy_px: 1361.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 15.5515944, lat_deg: -3.7889122, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: 15.5517641, lat_deg: -3.7891891, height_m: 4.7}
- {type: lidar, name: lidar_3, lon_deg: 15.5521908, lat_deg: -3.7886066, height_m: 7.4}
- {type: lidar, name: lidar_4, lon_deg: 15.5531661, lat_deg: -3.7908409, height_m: 7.1}
- {type: lidar, name: lidar_5, lon_deg: 15.5551055, lat_deg: -3.7899977, height_m: 6.4}
- {type: lidar, name: lidar_6, lon_deg: 15.5516357, lat_deg: -3.7911548, height_m: 6.4}
