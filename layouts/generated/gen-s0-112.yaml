# Generated site 112 (seed 0): basin harbour, coast facing 333 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-112
description: 'Generated site 112 (seed 0): basin harbour, coast facing 333 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -148.6969727, lat_deg: 28.9994195}
land_file: gen-s0-112_land.geojson
domain: {lon_min_deg: -148.7087302, lat_min_deg: 28.992293, lon_max_deg: -148.6852136, lat_max_deg: 29.0065449}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 299.4
    points:
    - [-148.6967572, 28.998137]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -148.6971266, lat_deg: 28.9962491, height_m: 18.1, yaw_deg: 334.7, pitch_deg: 4.6,
  fx_px: 2484.1, fy_px: 2484.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -148.6900821, lat_deg: 28.9994854, height_m: 8.2, yaw_deg: 325.3, pitch_deg: 7.4,
  fx_px: 632.5, fy_px: 632.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -148.701481, lat_deg: 28.9945422, height_m: 14.4, yaw_deg: 313.7, pitch_deg: 5.8,
  fx_px: 1338.8, fy_px: 1338.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -148.6986815, lat_deg: 28.9991305, height_m: 5.7}
