# Generated site 146 (seed 2): basin harbour, coast facing 38 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-146
description: 'Generated site 146 (seed 2): basin harbour, coast facing 38 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 150.5991077, lat_deg: -56.8879049}
land_file: gen-s2-146_land.geojson
domain: {lon_min_deg: 150.581994, lat_min_deg: -56.8974273, lon_max_deg: 150.6162127, lat_max_deg: -56.8783801}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 290.4
    points:
    - [150.6014313, -56.891547]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 150.5874846, lat_deg: -56.8877933, height_m: 8.5, yaw_deg: 58.2, pitch_deg: 2.4,
  fx_px: 1337.2, fy_px: 1337.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 150.5845193, lat_deg: -56.8855746, height_m: 21.3, yaw_deg: 64.8, pitch_deg: 7.4,
  fx_px: 1543.3, fy_px: 1543.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 150.5981956, lat_deg: -56.8909405, height_m: 24.1, yaw_deg: 30.8, pitch_deg: 5.8,
  fx_px: 665.0, fy_px: 665.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 150.6013585, lat_deg: -56.8897554, height_m: 6.1}
- {type: lidar, name: lidar_2, lon_deg: 150.6003531, lat_deg: -56.8893774, height_m: 4.4}
