# Generated site 83 (seed 1): basin harbour, coast facing 117 deg, 13 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-083
description: 'Generated site 83 (seed 1): basin harbour, coast facing 117 deg, 13 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -29.7863837, lat_deg: -26.6151118}
land_file: gen-s1-083_land.geojson
domain: {lon_min_deg: -29.7985981, lat_min_deg: -26.6234044, lon_max_deg: -29.774171, lat_max_deg: -26.6068182}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 317.0
    points:
    - [-29.7901793, -26.6141567]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -29.7916837, lat_deg: -26.6135651, height_m: 13.6, yaw_deg: 97.6, pitch_deg: 6.7,
  fx_px: 2069.5, fy_px: 2069.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -29.792145, lat_deg: -26.6135894, height_m: 11.9, yaw_deg: 117.7, pitch_deg: 7.4,
  fx_px: 1930.4, fy_px: 1930.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -29.7919328, lat_deg: -26.6137441, height_m: 15.3, yaw_deg: 94.7, pitch_deg: 6.1,
  fx_px: 2383.9, fy_px: 2383.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -29.7909144, lat_deg: -26.6123283, height_m: 29.4, yaw_deg: 132.9, pitch_deg: 7.7,
  fx_px: 629.6, fy_px: 629.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -29.7911319, lat_deg: -26.6124591, height_m: 28.7, yaw_deg: 128.2, pitch_deg: 7.9,
  fx_px: 735.8, fy_px: 735.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -29.7912301, lat_deg: -26.6126676, height_m: 26.5, yaw_deg: 137.5, pitch_deg: 7.7,
  fx_px: 729.0, fy_px: 729.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -29.7907433, lat_deg: -26.6116292, height_m: 27.1, yaw_deg: 138.4, pitch_deg: 7.9,
  fx_px: 601.5, fy_px: 601.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -29.7938896, lat_deg: -26.6178995, height_m: 8.3, yaw_deg: 143.8, pitch_deg: 2.8,
  fx_px: 533.0, fy_px: 533.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -29.7914052, lat_deg: -26.6133338, height_m: 24.8, yaw_deg: 138.5, pitch_deg: 7.8,
  fx_px: 1737.3, fy_px: 1737.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -29.7941117, lat_deg: -26.618095, height_m: 32.7, yaw_deg: 107.4, pitch_deg: 4.2,
  fx_px: 727.4, fy_px: 727.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -29.7912443, lat_deg: -26.6126749, height_m: 23.9, yaw_deg: 100.7, pitch_deg: 3.6,
  fx_px: 1163.6, fy_px: 1163.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -29.7931587, lat_deg: -26.6163841, height_m: 16.4, yaw_deg: 115.7, pitch_deg: 2.5,
  fx_px: 1309.4, fy_px: 1309.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -29.7938059, lat_deg: -26.6178204, height_m: 10.2, yaw_deg: 145.6, pitch_deg: 3.7,
  fx_px: 576.2, fy_px: 576.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -29.7876058, lat_deg: -26.6131676, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -29.7879692, lat_deg: -26.613898, height_m: 7.8}
- {type: lidar, name: lidar_3, lon_deg: -29.7880695, lat_deg: -26.6142413, height_m: 7.9}
- {type: lidar, name: lidar_4, lon_deg: -29.7898944, lat_deg: -26.6106178, height_m: 6.4}
- {type: lidar, name: lidar_5, lon_deg: -29.7903583, lat_deg: -26.6113349, height_m: 4.7}
