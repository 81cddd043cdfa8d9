# Generated site 153 (seed 0): open harbour, coast facing 139 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-153
description: 'Generated site 153 (seed 0): open harbour, coast facing 139 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 20.5464727, lat_deg: 26.5059967}
land_file: gen-s0-153_land.geojson
domain: {lon_min_deg: 20.5353187, lat_min_deg: 26.4980394, lon_max_deg: 20.5576283, lat_max_deg: 26.513953}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 228.2
    points:
    - [20.5433027, 26.5072869]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 20.5449055, lat_deg: 26.5100286, height_m: 21.9, yaw_deg: 130.6, pitch_deg: 5.7,
  fx_px: 468.1, fy_px: 468.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 20.541332, lat_deg: 26.5062901, height_m: 24.8, yaw_deg: 166.2, pitch_deg: 2.1,
  fx_px: 1152.4, fy_px: 1152.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 20.5389498, lat_deg: 26.5043576, height_m: 15.0, yaw_deg: 119.4, pitch_deg: 1.6,
  fx_px: 1150.2, fy_px: 1150.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 20.545704, lat_deg: 26.5104653, height_m: 23.1, yaw_deg: 138.8, pitch_deg: 4.8,
  fx_px: 470.8, fy_px: 470.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 20.5450042, lat_deg: 26.510169, height_m: 34.7, yaw_deg: 160.4, pitch_deg: 3.3,
  fx_px: 640.3, fy_px: 640.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 20.5437946, lat_deg: 26.5067722, height_m: 6.5}
