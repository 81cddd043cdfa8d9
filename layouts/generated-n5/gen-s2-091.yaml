# Generated site 91 (seed 2): estuary harbour, coast facing 190 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-091
description: 'Generated site 91 (seed 2): estuary harbour, coast facing 190 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -124.7777973, lat_deg: 8.8032685}
land_file: gen-s2-091_land.geojson
domain: {lon_min_deg: -124.7867852, lat_min_deg: 8.7957355, lon_max_deg: -124.7688091, lat_max_deg: 8.8108012}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 170.9
    points:
    - [-124.7770446, 8.8037071]
    - [-124.7699051, 8.8420866]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -124.7796089, lat_deg: 8.8074761, height_m: 29.1, yaw_deg: 215.8, pitch_deg: 5.4,
  fx_px: 1405.5, fy_px: 1405.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -124.7822998, lat_deg: 8.8076266, height_m: 14.1, yaw_deg: 218.6, pitch_deg: 2.3,
  fx_px: 1307.8, fy_px: 1307.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -124.7737421, lat_deg: 8.806318, height_m: 25.3, yaw_deg: 223.7, pitch_deg: 4.4,
  fx_px: 1633.9, fy_px: 1633.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -124.7778777, lat_deg: 8.8040719, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: -124.7761355, lat_deg: 8.8037513, height_m: 6.5}
