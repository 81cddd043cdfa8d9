# Generated site 75 (seed 0): estuary harbour, coast facing 212 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-075
description: 'Generated site 75 (seed 0): estuary harbour, coast facing 212 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 29.5095423, lat_deg: -19.1955534}
land_file: gen-s0-075_land.geojson
domain: {lon_min_deg: 29.4977059, lat_min_deg: -19.2021989, lon_max_deg: 29.5213778, lat_max_deg: -19.1889071}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 195.5
    points:
    - [29.5122089, -19.195184]
    - [29.5381862, -19.1557016]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 29.5092117, lat_deg: -19.19106, height_m: 24.6, yaw_deg: 218.1, pitch_deg: 4.8,
  fx_px: 702.1, fy_px: 702.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 29.5076149, lat_deg: -19.1902264, height_m: 21.8, yaw_deg: 180.3, pitch_deg: 4.1,
  fx_px: 2030.6, fy_px: 2030.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 29.5113889, lat_deg: -19.1924448, height_m: 30.7, yaw_deg: 200.8, pitch_deg: 3.4,
  fx_px: 481.0, fy_px: 481.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 29.5095877, lat_deg: -19.1912692, height_m: 30.8, yaw_deg: 245.7, pitch_deg: 7.1,
  fx_px: 1551.0, fy_px: 1551.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 29.508417, lat_deg: -19.1906346, height_m: 16.6, yaw_deg: 206.1, pitch_deg: 2.6,
  fx_px: 1873.1, fy_px: 1873.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 29.5133183, lat_deg: -19.195598, height_m: 5.3}
