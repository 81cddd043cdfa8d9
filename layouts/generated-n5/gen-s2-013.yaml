# Generated site 13 (seed 2): open harbour, coast facing 221 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-013
description: 'Generated site 13 (seed 2): open harbour, coast facing 221 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -119.0004014, lat_deg: -1.3114313}
land_file: gen-s2-013_land.geojson
domain: {lon_min_deg: -119.0108449, lat_min_deg: -1.3191652, lon_max_deg: -118.989958, lat_max_deg: -1.3036973}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 257.8
    points:
    - [-118.9997258, -1.3089358]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -118.9982802, lat_deg: -1.3088441, height_m: 28.6, yaw_deg: 239.7, pitch_deg: 3.7,
  fx_px: 692.6, fy_px: 692.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -118.9922062, lat_deg: -1.3133159, height_m: 29.8, yaw_deg: 186.8, pitch_deg: 4.0,
  fx_px: 2540.5, fy_px: 2540.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -119.0008909, lat_deg: -1.3055766, height_m: 21.7, yaw_deg: 245.7, pitch_deg: 6.7,
  fx_px: 1376.0, fy_px: 1376.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -118.9986223, lat_deg: -1.3084941, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: -119.0003473, lat_deg: -1.3096474, height_m: 5.1}
