# Generated site 168 (seed 0): open harbour, coast facing 295 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-168
description: 'Generated site 168 (seed 0): open harbour, coast facing 295 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 97.2278286, lat_deg: -19.6427149}
land_file: gen-s0-168_land.geojson
domain: {lon_min_deg: 97.2157575, lat_min_deg: -19.6494748, lon_max_deg: 97.2398988, lat_max_deg: -19.6359541}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 260.3
    points:
    - [97.228665, -19.6422947]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 97.2276173, lat_deg: -19.6468882, height_m: 16.2, yaw_deg: 269.1, pitch_deg: 2.4,
  fx_px: 710.9, fy_px: 710.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 97.2277688, lat_deg: -19.6463445, height_m: 27.2, yaw_deg: 262.6, pitch_deg: 7.2,
  fx_px: 495.5, fy_px: 495.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 97.2317738, lat_deg: -19.6384174, height_m: 9.1, yaw_deg: 320.7, pitch_deg: 6.1,
  fx_px: 1656.9, fy_px: 1656.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 97.2294562, lat_deg: -19.6432498, height_m: 6.0}
