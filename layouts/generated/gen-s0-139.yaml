# Generated site 139 (seed 0): estuary harbour, coast facing 11 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-139
description: 'Generated site 139 (seed 0): estuary harbour, coast facing 11 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 70.8946011, lat_deg: -6.716022}
land_file: gen-s0-139_land.geojson
domain: {lon_min_deg: 70.8848934, lat_min_deg: -6.7241301, lon_max_deg: 70.9043085, lat_max_deg: -6.7079137}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 171.1
    points:
    - [70.8957621, -6.7151216]
    - [70.8876044, -6.7556885]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 70.8931127, lat_deg: -6.7174259, height_m: 17.3, yaw_deg: 6.5, pitch_deg: 5.5,
  fx_px: 1392.3, fy_px: 1392.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 70.8976546, lat_deg: -6.7177356, height_m: 29.3, yaw_deg: 34.2, pitch_deg: 7.1,
  fx_px: 716.3, fy_px: 716.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 70.8887846, lat_deg: -6.7167017, height_m: 22.6, yaw_deg: 1.5, pitch_deg: 5.4,
  fx_px: 1758.0, fy_px: 1758.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 70.8899918, lat_deg: -6.7170018, height_m: 20.5, yaw_deg: 359.4, pitch_deg: 3.9,
  fx_px: 521.8, fy_px: 521.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 70.8989126, lat_deg: -6.7179729, height_m: 23.1, yaw_deg: 342.4, pitch_deg: 8.0,
  fx_px: 1373.9, fy_px: 1373.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 70.8996229, lat_deg: -6.7180826, height_m: 33.7, yaw_deg: 2.8, pitch_deg: 6.9,
  fx_px: 515.3, fy_px: 515.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 70.8965965, lat_deg: -6.7155014, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 70.8948457, lat_deg: -6.7151495, height_m: 7.5}
