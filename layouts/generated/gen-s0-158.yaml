# Generated site 158 (seed 0): basin harbour, coast facing 152 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-158
description: 'Generated site 158 (seed 0): basin harbour, coast facing 152 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 154.2645134, lat_deg: -12.9949169}
land_file: gen-s0-158_land.geojson
domain: {lon_min_deg: 154.2544302, lat_min_deg: -13.0014922, lon_max_deg: 154.2745961, lat_max_deg: -12.9883413}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 281.5
    points:
    - [154.2620088, -12.9932409]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 154.2634514, lat_deg: -12.9905237, height_m: 22.0, yaw_deg: 118.2, pitch_deg: 2.0,
  fx_px: 504.7, fy_px: 504.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 154.2605333, lat_deg: -12.9923242, height_m: 26.3, yaw_deg: 164.5, pitch_deg: 2.3,
  fx_px: 2418.1, fy_px: 2418.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 154.2635532, lat_deg: -12.9942102, height_m: 5.0}
