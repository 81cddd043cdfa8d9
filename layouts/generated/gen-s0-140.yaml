# Generated site 140 (seed 0): basin harbour, coast facing 263 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-140
description: 'Generated site 140 (seed 0): basin harbour, coast facing 263 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 1.3309629, lat_deg: -22.7332301}
land_file: gen-s0-140_land.geojson
domain: {lon_min_deg: 1.3185332, lat_min_deg: -22.7405077, lon_max_deg: 1.3433913, lat_max_deg: -22.7259515}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 335.7
    points:
    - [1.3348526, -22.7356995]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 1.3364193, lat_deg: -22.7341575, height_m: 29.3, yaw_deg: 285.8, pitch_deg: 1.2,
  fx_px: 1610.2, fy_px: 1610.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 1.3357562, lat_deg: -22.7315622, height_m: 18.0, yaw_deg: 284.5, pitch_deg: 4.9,
  fx_px: 1711.1, fy_px: 1711.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 1.3328296, lat_deg: -22.7370171, height_m: 7.9}
