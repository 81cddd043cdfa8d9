# Generated site 24 (seed 2): estuary harbour, coast facing 247 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-024
description: 'Generated site 24 (seed 2): estuary harbour, coast facing 247 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 10.7752068, lat_deg: 42.6211464}
land_file: gen-s2-024_land.geojson
domain: {lon_min_deg: 10.7636704, lat_min_deg: 42.6143447, lon_max_deg: 10.7867456, lat_max_deg: 42.6279469}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 176.1
    points:
    - [10.7751336, 42.621826]
    - [10.8212555, 42.6364298]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 10.7825451, lat_deg: 42.6181627, height_m: 9.2, yaw_deg: 223.6, pitch_deg: 1.3,
  fx_px: 655.2, fy_px: 655.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 10.7772329, lat_deg: 42.6258086, height_m: 18.6, yaw_deg: 236.5, pitch_deg: 3.0,
  fx_px: 661.7, fy_px: 661.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 10.7825533, lat_deg: 42.6182654, height_m: 22.9, yaw_deg: 270.2, pitch_deg: 2.4,
  fx_px: 623.5, fy_px: 623.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 10.7799802, lat_deg: 42.6244498, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 10.775884, lat_deg: 42.6210596, height_m: 7.2}
