# Generated site 140 (seed 2): basin harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-140
description: 'Generated site 140 (seed 2): basin harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 158.514275, lat_deg: -29.3330058}
land_file: gen-s2-140_land.geojson
domain: {lon_min_deg: 158.5012033, lat_min_deg: -29.341615, lon_max_deg: 158.5273445, lat_max_deg: -29.3243954}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 271.0
    points:
    - [158.5155658, -29.3303655]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 158.5100096, lat_deg: -29.3280709, height_m: 15.2, yaw_deg: 189.0, pitch_deg: 2.8,
  fx_px: 1555.4, fy_px: 1555.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 158.511041, lat_deg: -29.328383, height_m: 25.7, yaw_deg: 230.5, pitch_deg: 4.5,
  fx_px: 1402.2, fy_px: 1402.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 158.5116, lat_deg: -29.3286733, height_m: 18.7, yaw_deg: 210.2, pitch_deg: 7.5,
  fx_px: 625.6, fy_px: 625.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 158.5158239, lat_deg: -29.3319535, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 158.5167116, lat_deg: -29.3322094, height_m: 6.8}
