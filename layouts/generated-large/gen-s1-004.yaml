# Generated site 4 (seed 1): basin harbour, coast facing 170 deg, 10 camera(s) and 7 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-004
description: 'Generated site 4 (seed 1): basin harbour, coast facing 170 deg, 10 camera(s) and 7 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 41.6540354, lat_deg: 23.1444882}
land_file: gen-s1-004_land.geojson
domain: {lon_min_deg: 41.6444913, lat_min_deg: 23.1378581, lon_max_deg: 41.6635806, lat_max_deg: 23.1511178}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 272.2
    points:
    - [41.6511187, 23.1440081]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 41.658509, lat_deg: 23.1466912, height_m: 15.5, yaw_deg: 184.2, pitch_deg: 5.7,
  fx_px: 729.8, fy_px: 729.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 41.6582654, lat_deg: 23.146683, height_m: 15.4, yaw_deg: 197.3, pitch_deg: 5.5,
  fx_px: 635.8, fy_px: 635.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 41.654316, lat_deg: 23.1459665, height_m: 24.9, yaw_deg: 195.1, pitch_deg: 2.2,
  fx_px: 1232.8, fy_px: 1232.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 41.6540851, lat_deg: 23.1459055, height_m: 23.3, yaw_deg: 203.9, pitch_deg: 2.3,
  fx_px: 1341.4, fy_px: 1341.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 41.6539499, lat_deg: 23.146203, height_m: 27.3, yaw_deg: 199.2, pitch_deg: 2.6,
  fx_px: 1185.6, fy_px: 1185.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 41.6549526, lat_deg: 23.1459975, height_m: 30.0, yaw_deg: 137.1, pitch_deg: 6.8,
  fx_px: 519.1, fy_px: 519.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 41.6561805, lat_deg: 23.1468404, height_m: 12.0, yaw_deg: 176.6, pitch_deg: 2.2,
  fx_px: 1154.0, fy_px: 1154.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 41.6515217, lat_deg: 23.1456133, height_m: 17.8, yaw_deg: 149.8, pitch_deg: 3.7,
  fx_px: 554.0, fy_px: 554.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 41.6565993, lat_deg: 23.146926, height_m: 26.1, yaw_deg: 148.0, pitch_deg: 4.1,
  fx_px: 2096.2, fy_px: 2096.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 41.6487617, lat_deg: 23.1453165, height_m: 32.0, yaw_deg: 164.3, pitch_deg: 3.9,
  fx_px: 1455.1, fy_px: 1455.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 41.6521677, lat_deg: 23.1423731, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: 41.6528261, lat_deg: 23.1425223, height_m: 7.3}
- {type: lidar, name: lidar_3, lon_deg: 41.6531086, lat_deg: 23.1459712, height_m: 4.8}
- {type: lidar, name: lidar_4, lon_deg: 41.6540814, lat_deg: 23.1459359, height_m: 4.4}
- {type: lidar, name: lidar_5, lon_deg: 41.6493857, lat_deg: 23.1454863, height_m: 7.4}
- {type: lidar, name: lidar_6, lon_deg: 41.649075, lat_deg: 23.1455316, height_m: 7.4}
- {type: lidar, name: lidar_7, lon_deg: 41.6496786, lat_deg: 23.1457804, height_m: 7.7}
