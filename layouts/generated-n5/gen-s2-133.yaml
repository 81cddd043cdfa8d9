# Generated site 133 (seed 2): estuary harbour, coast facing 242 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-133
description: 'Generated site 133 (seed 2): estuary harbour, coast facing 242 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 2.1027591, lat_deg: 31.4326964}
land_file: gen-s2-133_land.geojson
domain: {lon_min_deg: 2.0903627, lat_min_deg: 31.4245695, lon_max_deg: 2.1151576, lat_max_deg: 31.440822}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 158.6
    points:
    - [2.1030228, 31.4334084]
    - [2.1496974, 31.454608]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 2.1053861, lat_deg: 31.435835, height_m: 10.8, yaw_deg: 271.8, pitch_deg: 3.4,
  fx_px: 2139.4, fy_px: 2139.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 2.1083706, lat_deg: 31.4328555, height_m: 30.9, yaw_deg: 267.4, pitch_deg: 7.5,
  fx_px: 572.1, fy_px: 572.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 2.1073049, lat_deg: 31.4339413, height_m: 34.7, yaw_deg: 232.0, pitch_deg: 7.3,
  fx_px: 619.4, fy_px: 619.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 2.1036493, lat_deg: 31.4328379, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 2.1068044, lat_deg: 31.4360826, height_m: 7.3}
