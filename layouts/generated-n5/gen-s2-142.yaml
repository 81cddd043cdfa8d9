# Generated site 142 (seed 2): basin harbour, coast facing 331 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-142
description: 'Generated site 142 (seed 2): basin harbour, coast facing 331 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 103.7608278, lat_deg: -25.2449422}
land_file: gen-s2-142_land.geojson
domain: {lon_min_deg: 103.7484881, lat_min_deg: -25.2529164, lon_max_deg: 103.7731658, lat_max_deg: -25.236967}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 294.6
    points:
    - [103.760133, -25.2467037]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 103.7586737, lat_deg: -25.2492569, height_m: 18.4, yaw_deg: 338.3, pitch_deg: 5.6,
  fx_px: 1624.8, fy_px: 1624.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 103.7586674, lat_deg: -25.2494217, height_m: 30.6, yaw_deg: 297.1, pitch_deg: 2.1,
  fx_px: 520.9, fy_px: 520.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 103.7581809, lat_deg: -25.2499067, height_m: 30.1, yaw_deg: 308.3, pitch_deg: 7.6,
  fx_px: 2573.4, fy_px: 2573.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 103.7583172, lat_deg: -25.2454046, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 103.7577639, lat_deg: -25.2457193, height_m: 6.2}
