# Generated site 113 (seed 0): basin harbour, coast facing 180 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-113
description: 'Generated site 113 (seed 0): basin harbour, coast facing 180 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 90.581023, lat_deg: -55.9344474}
land_file: gen-s0-113_land.geojson
domain: {lon_min_deg: 90.5626002, lat_min_deg: -55.9415434, lon_max_deg: 90.5994391, lat_max_deg: -55.9273486}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 281.4
    points:
    - [90.5863229, -55.9350624]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 90.5841552, lat_deg: -55.9336325, height_m: 19.3, yaw_deg: 189.7, pitch_deg: 3.3,
  fx_px: 635.5, fy_px: 635.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 90.5838063, lat_deg: -55.9336173, height_m: 31.2, yaw_deg: 195.7, pitch_deg: 5.7,
  fx_px: 629.5, fy_px: 629.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 90.5881082, lat_deg: -55.9365718, height_m: 6.4}
