# Generated site 167 (seed 0): open harbour, coast facing 30 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-167
description: 'Generated site 167 (seed 0): open harbour, coast facing 30 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -117.8657222, lat_deg: 34.9147092}
land_file: gen-s0-167_land.geojson
domain: {lon_min_deg: -117.8765208, lat_min_deg: 34.9050531, lon_max_deg: -117.8549211, lat_max_deg: 34.9243644}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.6
    points:
    - [-117.8642906, 34.9106395]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -117.8736678, lat_deg: 34.9148393, height_m: 30.4, yaw_deg: 56.7, pitch_deg: 5.5,
  fx_px: 722.6, fy_px: 722.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -117.8595608, lat_deg: 34.9081031, height_m: 30.9, yaw_deg: 14.7, pitch_deg: 6.4,
  fx_px: 1649.7, fy_px: 1649.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -117.8756974, lat_deg: 34.9157772, height_m: 8.4, yaw_deg: 51.7, pitch_deg: 1.4,
  fx_px: 2259.2, fy_px: 2259.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -117.8714568, lat_deg: 34.9141565, height_m: 28.4, yaw_deg: 27.0, pitch_deg: 1.5,
  fx_px: 566.9, fy_px: 566.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -117.865299, lat_deg: 34.9102784, height_m: 4.0}
