# Generated site 143 (seed 2): basin harbour, coast facing 332 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-143
description: 'Generated site 143 (seed 2): basin harbour, coast facing 332 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -101.7162954, lat_deg: -11.9712822}
land_file: gen-s2-143_land.geojson
domain: {lon_min_deg: -101.7274441, lat_min_deg: -11.9806088, lon_max_deg: -101.7051475, lat_max_deg: -11.9619551}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.0
    points:
    - [-101.7147518, -11.9738561]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -101.7138546, lat_deg: -11.975538, height_m: 23.7, yaw_deg: 311.2, pitch_deg: 7.7,
  fx_px: 1703.7, fy_px: 1703.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -101.7105035, lat_deg: -11.9737107, height_m: 26.1, yaw_deg: 332.2, pitch_deg: 7.2,
  fx_px: 565.8, fy_px: 565.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -101.7104967, lat_deg: -11.9737832, height_m: 12.6, yaw_deg: 303.6, pitch_deg: 3.7,
  fx_px: 2426.9, fy_px: 2426.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -101.7163583, lat_deg: -11.9723485, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: -101.7169319, lat_deg: -11.9726907, height_m: 5.3}
