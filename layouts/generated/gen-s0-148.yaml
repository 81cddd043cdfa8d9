# Generated site 148 (seed 0): open harbour, coast facing 173 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-148
description: 'Generated site 148 (seed 0): open harbour, coast facing 173 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 147.3071645, lat_deg: -44.6949741}
land_file: gen-s0-148_land.geojson
domain: {lon_min_deg: 147.2949317, lat_min_deg: -44.7035119, lon_max_deg: 147.3193938, lat_max_deg: -44.6864349}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 261.6
    points:
    - [147.3059558, -44.6944774]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 147.3089184, lat_deg: -44.6936942, height_m: 9.4, yaw_deg: 145.1, pitch_deg: 4.3,
  fx_px: 513.4, fy_px: 513.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 147.3032526, lat_deg: -44.6934452, height_m: 22.7, yaw_deg: 153.0, pitch_deg: 6.5,
  fx_px: 501.0, fy_px: 501.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 147.298616, lat_deg: -44.693661, height_m: 28.4, yaw_deg: 148.6, pitch_deg: 3.3,
  fx_px: 2261.4, fy_px: 2261.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 147.3071546, lat_deg: -44.6932659, height_m: 18.0, yaw_deg: 165.3, pitch_deg: 7.4,
  fx_px: 477.6, fy_px: 477.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 147.3061164, lat_deg: -44.6954478, height_m: 7.6}
