# Generated site 67 (seed 2): basin harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-067
description: 'Generated site 67 (seed 2): basin harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 43.976227, lat_deg: 7.1025287}
land_file: gen-s2-067_land.geojson
domain: {lon_min_deg: 43.9676631, lat_min_deg: 7.0932646, lon_max_deg: 43.9847914, lat_max_deg: 7.1117927}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 322.6
    points:
    - [43.9743098, 7.1030695]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 43.9823216, lat_deg: 7.101645, height_m: 30.9, yaw_deg: 169.8, pitch_deg: 7.4,
  fx_px: 493.1, fy_px: 493.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 43.9785918, lat_deg: 7.1032125, height_m: 12.3, yaw_deg: 184.9, pitch_deg: 6.5,
  fx_px: 2122.9, fy_px: 2122.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 43.9714058, lat_deg: 7.1059856, height_m: 9.0, yaw_deg: 199.1, pitch_deg: 4.0,
  fx_px: 1753.7, fy_px: 1753.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 43.9754873, lat_deg: 7.1007748, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 43.9749194, lat_deg: 7.1009556, height_m: 5.5}
