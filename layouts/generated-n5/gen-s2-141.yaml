# Generated site 141 (seed 2): open harbour, coast facing 102 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-141
description: 'Generated site 141 (seed 2): open harbour, coast facing 102 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 110.5106468, lat_deg: -34.1428505}
land_file: gen-s2-141_land.geojson
domain: {lon_min_deg: 110.4994558, lat_min_deg: -34.1524039, lon_max_deg: 110.5218354, lat_max_deg: -34.1332961}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 245.6
    points:
    - [110.511079, -34.1385987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 110.5083287, lat_deg: -34.1441841, height_m: 32.1, yaw_deg: 110.9, pitch_deg: 3.5,
  fx_px: 1481.4, fy_px: 1481.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 110.5093698, lat_deg: -34.1406335, height_m: 8.4, yaw_deg: 73.4, pitch_deg: 3.3,
  fx_px: 1903.6, fy_px: 1903.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 110.5098732, lat_deg: -34.1384654, height_m: 19.8, yaw_deg: 118.6, pitch_deg: 6.9,
  fx_px: 1707.3, fy_px: 1707.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 110.5100896, lat_deg: -34.1378757, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: 110.5120626, lat_deg: -34.1387683, height_m: 6.1}
