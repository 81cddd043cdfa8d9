# Generated site 104 (seed 1): open harbour, coast facing 104 deg, 24 camera(s) and 16 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-104
description: 'Generated site 104 (seed 1): open harbour, coast facing 104 deg, 24 camera(s) and 16 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 7.0119167, lat_deg: 40.9895594}
land_file: gen-s1-104_land.geojson
domain: {lon_min_deg: 6.9995367, lat_min_deg: 40.9808028, lon_max_deg: 7.0242999, lat_max_deg: 40.9983146}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 205.3
    points:
    - [7.0078374, 40.9892579]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 7.0069069, lat_deg: 40.9934389, height_m: 20.1, yaw_deg: 82.1, pitch_deg: 1.0,
  fx_px: 2154.2, fy_px: 2154.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 7.0068017, lat_deg: 40.9935573, height_m: 19.3, yaw_deg: 74.2, pitch_deg: 1.0,
  fx_px: 2401.4, fy_px: 2401.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 7.0067032, lat_deg: 40.9932735, height_m: 18.6, yaw_deg: 77.5, pitch_deg: 1.2,
  fx_px: 1998.7, fy_px: 1998.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 7.0064191, lat_deg: 40.9933121, height_m: 18.0, yaw_deg: 80.9, pitch_deg: 1.0,
  fx_px: 2377.8, fy_px: 2377.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 7.0067837, lat_deg: 40.9926796, height_m: 34.5, yaw_deg: 116.0, pitch_deg: 7.1,
  fx_px: 569.3, fy_px: 569.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 7.0066168, lat_deg: 40.992546, height_m: 35.0, yaw_deg: 112.8, pitch_deg: 6.6,
  fx_px: 492.8, fy_px: 492.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 7.0066637, lat_deg: 40.9926083, height_m: 35.0, yaw_deg: 120.4, pitch_deg: 7.4,
  fx_px: 627.2, fy_px: 627.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 7.0066971, lat_deg: 40.992856, height_m: 33.9, yaw_deg: 124.4, pitch_deg: 6.5,
  fx_px: 551.8, fy_px: 551.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 7.0092428, lat_deg: 40.996611, height_m: 18.1, yaw_deg: 92.0, pitch_deg: 2.2,
  fx_px: 1874.6, fy_px: 1874.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 7.0091111, lat_deg: 40.9966403, height_m: 20.8, yaw_deg: 101.9, pitch_deg: 1.4,
  fx_px: 2227.6, fy_px: 2227.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 7.0091925, lat_deg: 40.997279, height_m: 15.3, yaw_deg: 100.4, pitch_deg: 3.1,
  fx_px: 1964.5, fy_px: 1964.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 7.0067816, lat_deg: 40.992992, height_m: 11.8, yaw_deg: 125.5, pitch_deg: 7.9,
  fx_px: 1349.0, fy_px: 1349.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 7.00675, lat_deg: 40.989088, height_m: 13.6, yaw_deg: 125.5, pitch_deg: 2.8,
  fx_px: 732.2, fy_px: 732.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 7.0091371, lat_deg: 40.9959247, height_m: 18.5, yaw_deg: 132.9, pitch_deg: 1.4,
  fx_px: 1178.8, fy_px: 1178.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 7.0049679, lat_deg: 40.9845497, height_m: 23.1, yaw_deg: 120.2, pitch_deg: 5.4,
  fx_px: 658.0, fy_px: 658.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 7.0069443, lat_deg: 40.991175, height_m: 18.1, yaw_deg: 89.3, pitch_deg: 5.1,
  fx_px: 1545.0, fy_px: 1545.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 7.0083971, lat_deg: 40.9950645, height_m: 20.6, yaw_deg: 72.9, pitch_deg: 4.3,
  fx_px: 2382.1, fy_px: 2382.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 7.0055257, lat_deg: 40.9879204, height_m: 24.3, yaw_deg: 119.5, pitch_deg: 1.8,
  fx_px: 1369.4, fy_px: 1369.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 7.0093283, lat_deg: 40.9957336, height_m: 26.9, yaw_deg: 74.3, pitch_deg: 1.7,
  fx_px: 1387.3, fy_px: 1387.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 7.0046605, lat_deg: 40.9857899, height_m: 19.3, yaw_deg: 102.8, pitch_deg: 2.0,
  fx_px: 739.6, fy_px: 739.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 7.0091892, lat_deg: 40.996327, height_m: 13.6, yaw_deg: 82.2, pitch_deg: 5.2,
  fx_px: 555.7, fy_px: 555.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 7.0093169, lat_deg: 40.9959456, height_m: 8.9, yaw_deg: 88.1, pitch_deg: 2.9,
  fx_px: 2278.7, fy_px: 2278.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 7.0071057, lat_deg: 40.9904893, height_m: 24.8, yaw_deg: 116.6, pitch_deg: 3.5,
  fx_px: 491.5, fy_px: 491.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 7.0092306, lat_deg: 40.9967246, height_m: 27.9, yaw_deg: 115.3, pitch_deg: 2.4,
  fx_px: 2363.7, fy_px: 2363.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 7.0084405, lat_deg: 40.9891425, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: 7.007259, lat_deg: 40.9899257, height_m: 4.5}
- {type: lidar, name: lidar_3, lon_deg: 7.0071033, lat_deg: 40.989337, height_m: 4.9}
- {type: lidar, name: lidar_4, lon_deg: 7.0052684, lat_deg: 40.9874573, height_m: 6.7}
- {type: lidar, name: lidar_5, lon_deg: 7.0071142, lat_deg: 40.9895865, height_m: 4.9}
- {type: lidar, name: lidar_6, lon_deg: 7.0068226, lat_deg: 40.9893811, height_m: 5.4}
- {type: lidar, name: lidar_7, lon_deg: 7.0057494, lat_deg: 40.988089, height_m: 6.9}
- {type: lidar, name: lidar_8, lon_deg: 7.0058516, lat_deg: 40.9881703, height_m: 6.5}
- {type: lidar, name: lidar_9, lon_deg: 7.0056901, lat_deg: 40.9879447, height_m: 7.7}
- {type: lidar, name: lidar_10, lon_deg: 7.0056979, lat_deg: 40.9880275, height_m: 7.4}
- {type: lidar, name: lidar_11, lon_deg: 7.0063315, lat_deg: 40.9886034, height_m: 7.5}
- {type: lidar, name: lidar_12, lon_deg: 7.0068592, lat_deg: 40.9928562, height_m: 6.8}
- {type: lidar, name: lidar_13, lon_deg: 7.0065701, lat_deg: 40.9928834, height_m: 7.0}
- {type: lidar, name: lidar_14, lon_deg: 7.006723, lat_deg: 40.991948, height_m: 7.2}
- {type: lidar, name: lidar_15, lon_deg: 7.0072055, lat_deg: 40.9909963, height_m: 5.5}
- {type: lidar, name: lidar_16, lon_deg: 7.0072169, lat_deg: 40.9900812, height_m: 5.8}
