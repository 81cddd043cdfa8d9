# Generated site 48 (seed 2): basin harbour, coast facing 150 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-048
description: 'Generated site 48 (seed 2): basin harbour, coast facing 150 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -29.5843968, lat_deg: -45.1255113}
land_file: gen-s2-048_land.geojson
domain: {lon_min_deg: -29.5971907, lat_min_deg: -45.1322113, lon_max_deg: -29.5716058, lat_max_deg: -45.11881}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 275.3
    points:
    - [-29.5841347, -45.124662]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -29.5871507, lat_deg: -45.1244524, height_m: 21.9, yaw_deg: 134.4, pitch_deg: 1.3,
  fx_px: 596.5, fy_px: 596.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -29.5825734, lat_deg: -45.1227497, height_m: 18.6, yaw_deg: 164.6, pitch_deg: 5.0,
  fx_px: 468.0, fy_px: 468.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -29.5863033, lat_deg: -45.1238781, height_m: 15.9, yaw_deg: 121.7, pitch_deg: 5.3,
  fx_px: 1185.4, fy_px: 1185.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -29.5811898, lat_deg: -45.1251811, height_m: 8.0}
- {type: lidar, name: lidar_2, lon_deg: -29.5819853, lat_deg: -45.1255496, height_m: 4.8}
