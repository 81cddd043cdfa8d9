# Generated site 118 (seed 2): estuary harbour, coast facing 98 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-118
description: 'Generated site 118 (seed 2): estuary harbour, coast facing 98 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -68.7710628, lat_deg: 56.2479145}
land_file: gen-s2-118_land.geojson
domain: {lon_min_deg: -68.7914935, lat_min_deg: 56.2395305, lon_max_deg: -68.7506233, lat_max_deg: 56.256295}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 148.0
    points:
    - [-68.7717398, 56.2466596]
    - [-68.8563137, 56.2533227]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -68.7766199, lat_deg: 56.2450869, height_m: 15.8, yaw_deg: 116.3, pitch_deg: 1.3,
  fx_px: 1708.9, fy_px: 1708.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -68.7752184, lat_deg: 56.2484381, height_m: 10.4, yaw_deg: 123.1, pitch_deg: 4.4,
  fx_px: 1642.8, fy_px: 1642.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -68.7751716, lat_deg: 56.2515871, height_m: 11.2, yaw_deg: 81.3, pitch_deg: 1.2,
  fx_px: 637.3, fy_px: 637.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -68.7719357, lat_deg: 56.2473603, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -68.7722786, lat_deg: 56.246017, height_m: 5.4}
