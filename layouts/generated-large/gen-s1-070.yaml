# Generated site 70 (seed 1): open harbour, coast facing 80 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-070
description: 'Generated site 70 (seed 1): open harbour, coast facing 80 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 26.9063116, lat_deg: 57.4335174}
land_file: gen-s1-070_land.geojson
domain: {lon_min_deg: 26.8877863, lat_min_deg: 57.4267158, lon_max_deg: 26.9248437, lat_max_deg: 57.4403161}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.5
    points:
    - [26.90119, 57.4322108]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 26.8995879, lat_deg: 57.4326387, height_m: 12.0, yaw_deg: 65.5, pitch_deg: 8.0,
  fx_px: 505.9, fy_px: 505.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 26.8993577, lat_deg: 57.432602, height_m: 11.1, yaw_deg: 67.3, pitch_deg: 7.0,
  fx_px: 566.3, fy_px: 566.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 26.8989323, lat_deg: 57.4322896, height_m: 12.2, yaw_deg: 64.0, pitch_deg: 7.9,
  fx_px: 529.8, fy_px: 529.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 26.8981087, lat_deg: 57.4355481, height_m: 16.3, yaw_deg: 91.7, pitch_deg: 6.8,
  fx_px: 543.5, fy_px: 543.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 26.8978744, lat_deg: 57.4355562, height_m: 15.3, yaw_deg: 86.8, pitch_deg: 6.5,
  fx_px: 587.3, fy_px: 587.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 26.8988592, lat_deg: 57.4345275, height_m: 23.0, yaw_deg: 52.0, pitch_deg: 1.1,
  fx_px: 1773.2, fy_px: 1773.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 26.8993571, lat_deg: 57.4333641, height_m: 9.2, yaw_deg: 112.2, pitch_deg: 1.5,
  fx_px: 475.8, fy_px: 475.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 26.8985218, lat_deg: 57.4348618, height_m: 17.7, yaw_deg: 81.7, pitch_deg: 3.7,
  fx_px: 1283.1, fy_px: 1283.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 26.8983065, lat_deg: 57.4356701, height_m: 14.6, yaw_deg: 47.7, pitch_deg: 2.8,
  fx_px: 1366.7, fy_px: 1366.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 26.8978831, lat_deg: 57.4366411, height_m: 30.0, yaw_deg: 104.7, pitch_deg: 3.2,
  fx_px: 2286.9, fy_px: 2286.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 26.8990311, lat_deg: 57.4337889, height_m: 34.2, yaw_deg: 64.0, pitch_deg: 5.3,
  fx_px: 1487.4, fy_px: 1487.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 26.9023765, lat_deg: 57.4323288, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 26.8996094, lat_deg: 57.4326014, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: 26.8985131, lat_deg: 57.4352102, height_m: 4.8}
- {type: lidar, name: lidar_4, lon_deg: 26.8999308, lat_deg: 57.4318352, height_m: 6.1}
- {type: lidar, name: lidar_5, lon_deg: 26.899573, lat_deg: 57.4321796, height_m: 5.1}
