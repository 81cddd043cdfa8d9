# Generated site 142 (seed 0): basin harbour, coast facing 344 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-142
description: 'Generated site 142 (seed 0): basin harbour, coast facing 344 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 148.6140699, lat_deg: 18.5420472}
land_file: gen-s0-142_land.geojson
domain: {lon_min_deg: 148.6023912, lat_min_deg: 18.5350214, lon_max_deg: 148.6257494, lat_max_deg: 18.5490722}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 238.7
    points:
    - [148.6129561, 18.5393512]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 148.6203903, lat_deg: 18.5393187, height_m: 31.2, yaw_deg: 311.8, pitch_deg: 3.7,
  fx_px: 2371.8, fy_px: 2371.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 148.6151033, lat_deg: 18.5385383, height_m: 12.8, yaw_deg: 9.5, pitch_deg: 2.9,
  fx_px: 2048.4, fy_px: 2048.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 148.6170622, lat_deg: 18.5386307, height_m: 12.0, yaw_deg: 16.4, pitch_deg: 1.2,
  fx_px: 608.0, fy_px: 608.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 148.6117575, lat_deg: 18.5404558, height_m: 5.5}
