# Generated site 54 (seed 0): open harbour, coast facing 233 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-054
description: 'Generated site 54 (seed 0): open harbour, coast facing 233 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -178.9370273, lat_deg: -56.4557134}
land_file: gen-s0-054_land.geojson
domain: {lon_min_deg: -178.9525518, lat_min_deg: -56.4644313, lon_max_deg: -178.92151, lat_max_deg: -56.4469935}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 216.5
    points:
    - [-178.9338119, -56.4558571]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -178.925134, lat_deg: -56.4604899, height_m: 17.5, yaw_deg: 266.6, pitch_deg: 1.5,
  fx_px: 565.9, fy_px: 565.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -178.9266484, lat_deg: -56.4595513, height_m: 23.1, yaw_deg: 260.6, pitch_deg: 4.3,
  fx_px: 1393.0, fy_px: 1393.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -178.9346362, lat_deg: -56.456199, height_m: 7.1}
