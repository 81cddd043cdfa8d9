# Generated site 45 (seed 0): basin harbour, coast facing 77 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-045
description: 'Generated site 45 (seed 0): basin harbour, coast facing 77 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -115.4441705, lat_deg: 39.9206501}
land_file: gen-s0-045_land.geojson
domain: {lon_min_deg: -115.4584997, lat_min_deg: 39.9142022, lon_max_deg: -115.4298386, lat_max_deg: 39.9270961}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 331.8
    points:
    - [-115.447212, 39.9220567]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -115.4492727, lat_deg: 39.9215221, height_m: 32.6, yaw_deg: 59.1, pitch_deg: 2.6,
  fx_px: 2171.2, fy_px: 2171.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -115.447186, lat_deg: 39.9165732, height_m: 24.0, yaw_deg: 65.6, pitch_deg: 1.1,
  fx_px: 533.1, fy_px: 533.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -115.445307, lat_deg: 39.9238737, height_m: 4.0}
