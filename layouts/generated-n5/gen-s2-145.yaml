# Generated site 145 (seed 2): open harbour, coast facing 168 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-145
description: 'Generated site 145 (seed 2): open harbour, coast facing 168 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 8.4303909, lat_deg: -43.9350702}
land_file: gen-s2-145_land.geojson
domain: {lon_min_deg: 8.4187696, lat_min_deg: -43.9437085, lon_max_deg: 8.4420088, lat_max_deg: -43.9264307}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.7
    points:
    - [8.4265274, -43.9349874]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 8.4268911, lat_deg: -43.9344121, height_m: 9.9, yaw_deg: 166.7, pitch_deg: 7.1,
  fx_px: 2017.1, fy_px: 2017.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 8.432256, lat_deg: -43.9336254, height_m: 26.0, yaw_deg: 138.2, pitch_deg: 3.8,
  fx_px: 1226.2, fy_px: 1226.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 8.4215084, lat_deg: -43.9348306, height_m: 21.7, yaw_deg: 147.0, pitch_deg: 7.5,
  fx_px: 565.4, fy_px: 565.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 8.4270425, lat_deg: -43.9341224, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: 8.4267111, lat_deg: -43.9356281, height_m: 7.6}
