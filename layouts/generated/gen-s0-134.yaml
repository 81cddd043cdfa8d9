# Generated site 134 (seed 0): open harbour, coast facing 304 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-134
description: 'Generated site 134 (seed 0): open harbour, coast facing 304 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 175.9863777, lat_deg: 42.9629173}
land_file: gen-s0-134_land.geojson
domain: {lon_min_deg: 175.972273, lat_min_deg: 42.9534202, lon_max_deg: 176.0004866, lat_max_deg: 42.9724126}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 248.7
    points:
    - [175.9903349, 42.9629626]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 175.99498, lat_deg: 42.9671908, height_m: 34.8, yaw_deg: 304.0, pitch_deg: 7.9,
  fx_px: 1807.3, fy_px: 1807.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 175.9874276, lat_deg: 42.9581701, height_m: 34.9, yaw_deg: 289.5, pitch_deg: 6.1,
  fx_px: 1903.3, fy_px: 1903.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 175.9849631, lat_deg: 42.9556728, height_m: 34.5, yaw_deg: 308.3, pitch_deg: 6.9,
  fx_px: 1555.0, fy_px: 1555.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 175.984393, lat_deg: 42.9542393, height_m: 35.0, yaw_deg: 315.7, pitch_deg: 1.6,
  fx_px: 464.7, fy_px: 464.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 175.9882741, lat_deg: 42.9590268, height_m: 9.7, yaw_deg: 332.7, pitch_deg: 2.8,
  fx_px: 2284.0, fy_px: 2284.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 175.9916034, lat_deg: 42.9624519, height_m: 28.2, yaw_deg: 329.9, pitch_deg: 1.5,
  fx_px: 2148.7, fy_px: 2148.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 175.989367, lat_deg: 42.9634489, height_m: 5.3}
