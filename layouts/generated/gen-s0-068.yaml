# Generated site 68 (seed 0): open harbour, coast facing 128 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-068
description: 'Generated site 68 (seed 0): open harbour, coast facing 128 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 157.4717714, lat_deg: 0.6909071}
land_file: gen-s0-068_land.geojson
domain: {lon_min_deg: 157.4624804, lat_min_deg: 0.6834775, lon_max_deg: 157.4810625, lat_max_deg: 0.6983366}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 246.5
    points:
    - [157.4698354, 0.6919454]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 157.4733461, lat_deg: 0.6979331, height_m: 26.3, yaw_deg: 131.6, pitch_deg: 4.6,
  fx_px: 578.7, fy_px: 578.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 157.4716994, lat_deg: 0.6960347, height_m: 15.8, yaw_deg: 143.6, pitch_deg: 4.8,
  fx_px: 701.3, fy_px: 701.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 157.465448, lat_deg: 0.6876222, height_m: 11.0, yaw_deg: 106.6, pitch_deg: 5.4,
  fx_px: 588.1, fy_px: 588.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 157.4706433, lat_deg: 0.6944603, height_m: 5.9}
