# Generated site 120 (seed 0): estuary harbour, coast facing 160 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-120
description: 'Generated site 120 (seed 0): estuary harbour, coast facing 160 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 128.2765696, lat_deg: -12.07043}
land_file: gen-s0-120_land.geojson
domain: {lon_min_deg: 128.2647286, lat_min_deg: -12.0786891, lon_max_deg: 128.2884098, lat_max_deg: -12.0621704}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 197.5
    points:
    - [128.2728027, -12.0705865]
    - [128.2558984, -12.0243086]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 128.2700778, lat_deg: -12.068263, height_m: 10.1, yaw_deg: 127.6, pitch_deg: 1.2,
  fx_px: 1649.0, fy_px: 1649.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 128.2772505, lat_deg: -12.0660245, height_m: 30.3, yaw_deg: 132.6, pitch_deg: 2.3,
  fx_px: 2572.9, fy_px: 2572.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 128.2738559, lat_deg: -12.0679991, height_m: 10.2, yaw_deg: 132.5, pitch_deg: 5.9,
  fx_px: 1644.7, fy_px: 1644.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 128.2689579, lat_deg: -12.0690429, height_m: 17.5, yaw_deg: 174.1, pitch_deg: 4.8,
  fx_px: 1211.2, fy_px: 1211.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 128.2738068, lat_deg: -12.0700103, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: 128.2703096, lat_deg: -12.0673028, height_m: 4.4}
