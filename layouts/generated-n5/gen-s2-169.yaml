# Generated site 169 (seed 2): basin harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-169
description: 'Generated site 169 (seed 2): basin harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -94.7710945, lat_deg: -59.2464024}
land_file: gen-s2-169_land.geojson
domain: {lon_min_deg: -94.7889313, lat_min_deg: -59.2545742, lon_max_deg: -94.7532663, lat_max_deg: -59.2382282}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.7
    points:
    - [-94.7635212, -59.2471255]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 600.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -94.7621407, lat_deg: -59.2491038, height_m: 13.6, yaw_deg: 11.9, pitch_deg: 1.7,
  fx_px: 1418.9, fy_px: 1418.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -94.7748328, lat_deg: -59.2474956, height_m: 23.1, yaw_deg: 25.1, pitch_deg: 6.3,
  fx_px: 635.1, fy_px: 635.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -94.7663388, lat_deg: -59.248792, height_m: 21.9, yaw_deg: 29.1, pitch_deg: 6.7,
  fx_px: 2531.9, fy_px: 2531.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -94.7659582, lat_deg: -59.2450711, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: -94.7645983, lat_deg: -59.2451516, height_m: 4.7}
