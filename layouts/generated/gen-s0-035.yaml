# Generated site 35 (seed 0): estuary harbour, coast facing 168 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-035
description: 'Generated site 35 (seed 0): estuary harbour, coast facing 168 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 27.2694348, lat_deg: 14.0797736}
land_file: gen-s0-035_land.geojson
domain: {lon_min_deg: 27.2603995, lat_min_deg: 14.0711644, lon_max_deg: 27.2784707, lat_max_deg: 14.0883824}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 204.7
    points:
    - [27.2691672, 14.0807977]
    - [27.2614526, 14.1175508]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 27.2632834, lat_deg: 14.0811985, height_m: 17.8, yaw_deg: 164.6, pitch_deg: 5.1,
  fx_px: 2485.8, fy_px: 2485.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 27.2667764, lat_deg: 14.0824302, height_m: 28.1, yaw_deg: 186.9, pitch_deg: 3.6,
  fx_px: 2422.3, fy_px: 2422.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 27.2703078, lat_deg: 14.081238, height_m: 4.9}
