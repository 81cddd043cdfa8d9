# Generated site 174 (seed 0): basin harbour, coast facing 290 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-174
description: 'Generated site 174 (seed 0): basin harbour, coast facing 290 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -162.5386194, lat_deg: 21.9001128}
land_file: gen-s0-174_land.geojson
domain: {lon_min_deg: -162.5504717, lat_min_deg: 21.891787, lon_max_deg: -162.5267657, lat_max_deg: 21.9084378}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 291.2
    points:
    - [-162.5380629, 21.9006416]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -162.5373012, lat_deg: 21.8962926, height_m: 32.3, yaw_deg: 281.3, pitch_deg: 4.5,
  fx_px: 1484.6, fy_px: 1484.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -162.5366283, lat_deg: 21.9011353, height_m: 14.3, yaw_deg: 265.7, pitch_deg: 5.9,
  fx_px: 1681.8, fy_px: 1681.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -162.5383375, lat_deg: 21.8939764, height_m: 12.6, yaw_deg: 277.1, pitch_deg: 2.2,
  fx_px: 531.5, fy_px: 531.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -162.5365548, lat_deg: 21.9014738, height_m: 29.8, yaw_deg: 307.5, pitch_deg: 2.2,
  fx_px: 537.3, fy_px: 537.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -162.5401801, lat_deg: 21.8994959, height_m: 7.5}
