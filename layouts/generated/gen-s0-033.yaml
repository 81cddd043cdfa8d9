# Generated site 33 (seed 0): open harbour, coast facing 330 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-033
description: 'Generated site 33 (seed 0): open harbour, coast facing 330 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 27.2191499, lat_deg: 1.1115028}
land_file: gen-s0-033_land.geojson
domain: {lon_min_deg: 27.2089757, lat_min_deg: 1.1029398, lon_max_deg: 27.229324, lat_max_deg: 1.1200659}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 246.2
    points:
    - [27.2185329, 1.1089012]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 27.2239674, lat_deg: 1.111742, height_m: 24.0, yaw_deg: 305.5, pitch_deg: 3.4,
  fx_px: 2455.1, fy_px: 2455.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 27.2181212, lat_deg: 1.1070703, height_m: 26.7, yaw_deg: 1.6, pitch_deg: 6.9,
  fx_px: 1929.6, fy_px: 1929.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 27.226249, lat_deg: 1.1121687, height_m: 29.8, yaw_deg: 331.9, pitch_deg: 5.7,
  fx_px: 1169.1, fy_px: 1169.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 27.2189982, lat_deg: 1.1080994, height_m: 8.1, yaw_deg: 311.3, pitch_deg: 5.4,
  fx_px: 1188.8, fy_px: 1188.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 27.2179276, lat_deg: 1.107109, height_m: 6.0}
