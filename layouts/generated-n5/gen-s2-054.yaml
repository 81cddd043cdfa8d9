# Generated site 54 (seed 2): estuary harbour, coast facing 141 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-054
description: 'Generated site 54 (seed 2): estuary harbour, coast facing 141 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -145.2727304, lat_deg: 38.6035443}
land_file: gen-s2-054_land.geojson
domain: {lon_min_deg: -145.2851434, lat_min_deg: 38.5948156, lon_max_deg: -145.2603145, lat_max_deg: 38.6122717}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 154.8
    points:
    - [-145.2704828, 38.6051047]
    - [-145.3032058, 38.6373185]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 600.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -145.2738399, lat_deg: 38.6060755, height_m: 28.4, yaw_deg: 157.1, pitch_deg: 1.7,
  fx_px: 521.2, fy_px: 521.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -145.268483, lat_deg: 38.6090728, height_m: 22.1, yaw_deg: 144.1, pitch_deg: 3.6,
  fx_px: 1229.2, fy_px: 1229.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -145.2757571, lat_deg: 38.6049753, height_m: 8.9, yaw_deg: 140.1, pitch_deg: 5.3,
  fx_px: 1967.5, fy_px: 1967.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -145.2699136, lat_deg: 38.6057255, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: -145.2713811, lat_deg: 38.6048081, height_m: 5.8}
