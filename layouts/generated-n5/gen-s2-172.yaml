# Generated site 172 (seed 2): basin harbour, coast facing 116 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-172
description: 'Generated site 172 (seed 2): basin harbour, coast facing 116 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 42.2187541, lat_deg: 32.9061279}
land_file: gen-s2-172_land.geojson
domain: {lon_min_deg: 42.2054784, lat_min_deg: 32.8973975, lon_max_deg: 42.2320325, lat_max_deg: 32.9148568}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 267.3
    points:
    - [42.2132098, 32.9036463]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 42.2165675, lat_deg: 32.9121167, height_m: 28.7, yaw_deg: 135.8, pitch_deg: 3.8,
  fx_px: 1267.1, fy_px: 1267.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 42.2157667, lat_deg: 32.9110214, height_m: 12.9, yaw_deg: 121.1, pitch_deg: 7.3,
  fx_px: 758.1, fy_px: 758.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 42.2165705, lat_deg: 32.9121099, height_m: 25.5, yaw_deg: 139.2, pitch_deg: 5.7,
  fx_px: 1973.6, fy_px: 1973.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 42.215508, lat_deg: 32.9043919, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 42.2153256, lat_deg: 32.9039858, height_m: 5.1}
