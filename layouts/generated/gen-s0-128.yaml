# Generated site 128 (seed 0): estuary harbour, coast facing 153 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-128
description: 'Generated site 128 (seed 0): estuary harbour, coast facing 153 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 108.9823714, lat_deg: -0.5988845}
land_file: gen-s0-128_land.geojson
domain: {lon_min_deg: 108.9736773, lat_min_deg: -0.6056236, lon_max_deg: 108.9910654, lat_max_deg: -0.5921455}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 183.4
    points:
    - [108.9801006, -0.600817]
    - [108.9633531, -0.5672274]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 108.9853014, lat_deg: -0.594994, height_m: 31.3, yaw_deg: 132.5, pitch_deg: 5.1,
  fx_px: 2199.1, fy_px: 2199.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 108.9848434, lat_deg: -0.5954728, height_m: 29.7, yaw_deg: 119.4, pitch_deg: 3.6,
  fx_px: 586.0, fy_px: 586.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 108.9775605, lat_deg: -0.5991316, height_m: 13.6, yaw_deg: 169.4, pitch_deg: 2.0,
  fx_px: 539.1, fy_px: 539.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 108.9773981, lat_deg: -0.5977839, height_m: 4.6}
