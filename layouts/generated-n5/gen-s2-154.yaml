# Generated site 154 (seed 2): basin harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-154
description: 'Generated site 154 (seed 2): basin harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 100.1999686, lat_deg: -29.8908089}
land_file: gen-s2-154_land.geojson
domain: {lon_min_deg: 100.1905714, lat_min_deg: -29.8980465, lon_max_deg: 100.2093646, lat_max_deg: -29.8835707}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.9
    points:
    - [100.1964912, -29.8903103]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 100.1970632, lat_deg: -29.8863728, height_m: 10.1, yaw_deg: 141.9, pitch_deg: 4.5,
  fx_px: 1295.6, fy_px: 1295.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 100.195662, lat_deg: -29.889207, height_m: 8.7, yaw_deg: 123.2, pitch_deg: 4.8,
  fx_px: 586.1, fy_px: 586.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 100.1975457, lat_deg: -29.8852825, height_m: 29.0, yaw_deg: 125.2, pitch_deg: 5.3,
  fx_px: 1628.1, fy_px: 1628.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 100.1986754, lat_deg: -29.889156, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 100.1984478, lat_deg: -29.889701, height_m: 4.6}
