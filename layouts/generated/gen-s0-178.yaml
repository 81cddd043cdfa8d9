# Generated site 178 (seed 0): open harbour, coast facing 279 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-178
description: 'Generated site 178 (seed 0): open harbour, coast facing 279 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 146.0687129, lat_deg: 57.3776436}
land_file: gen-s0-178_land.geojson
domain: {lon_min_deg: 146.0514358, lat_min_deg: 57.3693268, lon_max_deg: 146.0859979, lat_max_deg: 57.385958}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 249.3
    points:
    - [146.0707923, 57.3740814]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 146.0737369, lat_deg: 57.3760399, height_m: 28.9, yaw_deg: 289.1, pitch_deg: 4.9,
  fx_px: 581.1, fy_px: 581.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 146.0720811, lat_deg: 57.3722056, height_m: 34.1, yaw_deg: 250.5, pitch_deg: 4.9,
  fx_px: 2051.1, fy_px: 2051.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 146.0724379, lat_deg: 57.3734002, height_m: 6.9}
