# Generated site 12 (seed 0): open harbour, coast facing 346 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-012
description: 'Generated site 12 (seed 0): open harbour, coast facing 346 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 47.0182522, lat_deg: -25.2744207}
land_file: gen-s0-012_land.geojson
domain: {lon_min_deg: 47.0084809, lat_min_deg: -25.2822987, lon_max_deg: 47.0280224, lat_max_deg: -25.2665419}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 261.4
    points:
    - [47.0210331, -25.2738011]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 47.0175198, lat_deg: -25.2758445, height_m: 20.7, yaw_deg: 348.9, pitch_deg: 1.8,
  fx_px: 528.6, fy_px: 528.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 47.0157318, lat_deg: -25.2765763, height_m: 34.9, yaw_deg: 345.5, pitch_deg: 6.7,
  fx_px: 680.2, fy_px: 680.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 47.0134894, lat_deg: -25.2768021, height_m: 17.2, yaw_deg: 346.8, pitch_deg: 7.5,
  fx_px: 532.8, fy_px: 532.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 47.016638, lat_deg: -25.2763981, height_m: 25.8, yaw_deg: 0.3, pitch_deg: 1.7,
  fx_px: 1776.8, fy_px: 1776.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 47.0247012, lat_deg: -25.2741279, height_m: 7.3}
