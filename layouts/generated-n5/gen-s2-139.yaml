# Generated site 139 (seed 2): estuary harbour, coast facing 53 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-139
description: 'Generated site 139 (seed 2): estuary harbour, coast facing 53 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 126.6285087, lat_deg: 30.3444522}
land_file: gen-s2-139_land.geojson
domain: {lon_min_deg: 126.6157578, lat_min_deg: 30.3363856, lon_max_deg: 126.6412617, lat_max_deg: 30.3525175}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 201.2
    points:
    - [126.6273436, 30.3437009]
    - [126.5840095, 30.3157886]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 126.621793, lat_deg: 30.3454425, height_m: 8.2, yaw_deg: 52.5, pitch_deg: 2.9,
  fx_px: 640.5, fy_px: 640.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 126.6276571, lat_deg: 30.3390454, height_m: 32.5, yaw_deg: 29.2, pitch_deg: 2.5,
  fx_px: 1650.8, fy_px: 1650.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 126.628501, lat_deg: 30.337666, height_m: 28.1, yaw_deg: 50.1, pitch_deg: 6.2,
  fx_px: 1886.8, fy_px: 1886.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 126.6263636, lat_deg: 30.3444979, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: 126.6245474, lat_deg: 30.3403701, height_m: 5.9}
