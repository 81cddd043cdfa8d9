# Generated site 2 (seed 2): open harbour, coast facing 260 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-002
description: 'Generated site 2 (seed 2): open harbour, coast facing 260 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -125.2303982, lat_deg: -58.8110077}
land_file: gen-s2-002_land.geojson
domain: {lon_min_deg: -125.2472409, lat_min_deg: -58.8208307, lon_max_deg: -125.2135649, lat_max_deg: -58.8011824}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 201.3
    points:
    - [-125.2263592, -58.8120027]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -125.2251173, lat_deg: -58.813137, height_m: 14.3, yaw_deg: 227.7, pitch_deg: 3.3,
  fx_px: 1685.9, fy_px: 1685.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -125.2256655, lat_deg: -58.8086274, height_m: 20.3, yaw_deg: 225.6, pitch_deg: 7.9,
  fx_px: 2292.5, fy_px: 2292.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -125.2233223, lat_deg: -58.8167016, height_m: 32.9, yaw_deg: 276.2, pitch_deg: 4.7,
  fx_px: 506.2, fy_px: 506.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -125.2251304, lat_deg: -58.8124343, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: -125.2271809, lat_deg: -58.8120802, height_m: 4.3}
