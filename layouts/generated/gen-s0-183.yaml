# Generated site 183 (seed 0): basin harbour, coast facing 19 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-183
description: 'Generated site 183 (seed 0): basin harbour, coast facing 19 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -135.5598256, lat_deg: -23.3065526}
land_file: gen-s0-183_land.geojson
domain: {lon_min_deg: -135.5695477, lat_min_deg: -23.3157303, lon_max_deg: -135.5501049, lat_max_deg: -23.2973743}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 264.8
    points:
    - [-135.5572082, -23.3074671]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -135.5587655, lat_deg: -23.308264, height_m: 16.9, yaw_deg: 4.6, pitch_deg: 4.0,
  fx_px: 1893.0, fy_px: 1893.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -135.5615788, lat_deg: -23.3072973, height_m: 29.9, yaw_deg: 359.4, pitch_deg: 3.5,
  fx_px: 1907.6, fy_px: 1907.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -135.5648671, lat_deg: -23.3068259, height_m: 22.3, yaw_deg: 356.2, pitch_deg: 6.9,
  fx_px: 607.9, fy_px: 607.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -135.557991, lat_deg: -23.3085579, height_m: 11.2, yaw_deg: 5.5, pitch_deg: 1.9,
  fx_px: 649.1, fy_px: 649.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -135.558052, lat_deg: -23.3055346, height_m: 5.4}
