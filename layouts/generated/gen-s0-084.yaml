# Generated site 84 (seed 0): open harbour, coast facing 98 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-084
description: 'Generated site 84 (seed 0): open harbour, coast facing 98 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -30.1371436, lat_deg: 47.0578682}
land_file: gen-s0-084_land.geojson
domain: {lon_min_deg: -30.1532194, lat_min_deg: 47.0489277, lon_max_deg: -30.1210625, lat_max_deg: 47.0668065}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 241.2
    points:
    - [-30.1404361, 47.0607091]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -30.1437059, lat_deg: 47.0539435, height_m: 17.2, yaw_deg: 64.2, pitch_deg: 7.3,
  fx_px: 720.9, fy_px: 720.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -30.1420369, lat_deg: 47.0603836, height_m: 34.8, yaw_deg: 121.7, pitch_deg: 5.1,
  fx_px: 1231.0, fy_px: 1231.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -30.1392876, lat_deg: 47.0605949, height_m: 4.5}
