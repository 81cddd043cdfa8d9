# Generated site 68 (seed 2): basin harbour, coast facing 192 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-068
description: 'Generated site 68 (seed 2): basin harbour, coast facing 192 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 98.1664738, lat_deg: -48.1700112}
land_file: gen-s2-068_land.geojson
domain: {lon_min_deg: 98.1517711, lat_min_deg: -48.1770003, lon_max_deg: 98.1811726, lat_max_deg: -48.1630202}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 313.5
    points:
    - [98.1642747, -48.1696801]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 98.1715936, lat_deg: -48.1694417, height_m: 10.5, yaw_deg: 177.0, pitch_deg: 1.8,
  fx_px: 681.0, fy_px: 681.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 98.1668047, lat_deg: -48.1685646, height_m: 29.1, yaw_deg: 212.7, pitch_deg: 7.9,
  fx_px: 591.1, fy_px: 591.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 98.1744859, lat_deg: -48.1692835, height_m: 8.8, yaw_deg: 175.2, pitch_deg: 3.0,
  fx_px: 1375.8, fy_px: 1375.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 98.1650079, lat_deg: -48.1718861, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: 98.1658696, lat_deg: -48.1719737, height_m: 7.1}
