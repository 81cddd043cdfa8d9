# Generated site 1 (seed 0): estuary harbour, coast facing 85 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-001
description: 'Generated site 1 (seed 0): estuary harbour, coast facing 85 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 20.5696981, lat_deg: 36.1089704}
land_file: gen-s0-001_land.geojson
domain: {lon_min_deg: 20.5554543, lat_min_deg: 36.1024498, lon_max_deg: 20.5839442, lat_max_deg: 36.1154894}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 160.5
    points:
    - [20.5693411, 36.1094675]
    - [20.5106168, 36.1053711]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 20.5668565, lat_deg: 36.108122, height_m: 14.2, yaw_deg: 108.3, pitch_deg: 2.8,
  fx_px: 1373.2, fy_px: 1373.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 20.5672718, lat_deg: 36.1072857, height_m: 23.5, yaw_deg: 95.0, pitch_deg: 7.4,
  fx_px: 1281.2, fy_px: 1281.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 20.5671655, lat_deg: 36.1075682, height_m: 10.2, yaw_deg: 76.8, pitch_deg: 7.5,
  fx_px: 1348.6, fy_px: 1348.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 20.5673332, lat_deg: 36.1073785, height_m: 34.1, yaw_deg: 64.5, pitch_deg: 2.3,
  fx_px: 1661.0, fy_px: 1661.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 20.5667057, lat_deg: 36.1124408, height_m: 34.4, yaw_deg: 80.3, pitch_deg: 2.4,
  fx_px: 621.8, fy_px: 621.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 20.5665782, lat_deg: 36.1115031, height_m: 19.6, yaw_deg: 57.5, pitch_deg: 7.9,
  fx_px: 1182.8, fy_px: 1182.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 20.5668578, lat_deg: 36.1078253, height_m: 24.4, yaw_deg: 54.9, pitch_deg: 4.1,
  fx_px: 531.4, fy_px: 531.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 20.5691685, lat_deg: 36.1086735, height_m: 7.1}
