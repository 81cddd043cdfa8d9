# Generated site 179 (seed 2): basin harbour, coast facing 48 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-179
description: 'Generated site 179 (seed 2): basin harbour, coast facing 48 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 174.8174597, lat_deg: 37.7881324}
land_file: gen-s2-179_land.geojson
domain: {lon_min_deg: 174.8047728, lat_min_deg: 37.7813177, lon_max_deg: 174.8301489, lat_max_deg: 37.7949458}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 300.5
    points:
    - [174.8190947, 37.7865362]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 174.8108802, lat_deg: 37.7902871, height_m: 17.1, yaw_deg: 27.0, pitch_deg: 4.4,
  fx_px: 667.0, fy_px: 667.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 174.8205559, lat_deg: 37.7826909, height_m: 26.4, yaw_deg: 67.5, pitch_deg: 2.3,
  fx_px: 461.2, fy_px: 461.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 174.8133058, lat_deg: 37.7889576, height_m: 19.4, yaw_deg: 17.7, pitch_deg: 1.4,
  fx_px: 1526.8, fy_px: 1526.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 174.8195824, lat_deg: 37.7886232, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: 174.8191919, lat_deg: 37.7889139, height_m: 4.6}
