# Generated site 59 (seed 2): basin harbour, coast facing 302 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-059
description: 'Generated site 59 (seed 2): basin harbour, coast facing 302 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 80.4192879, lat_deg: 14.6190228}
land_file: gen-s2-059_land.geojson
domain: {lon_min_deg: 80.4081534, lat_min_deg: 14.610884, lon_max_deg: 80.4304231, lat_max_deg: 14.6271612}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 325.5
    points:
    - [80.4207797, 14.6202544]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 80.424266, lat_deg: 14.6234955, height_m: 17.2, yaw_deg: 326.6, pitch_deg: 3.4,
  fx_px: 733.6, fy_px: 733.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 80.4180596, lat_deg: 14.613186, height_m: 19.8, yaw_deg: 286.7, pitch_deg: 5.4,
  fx_px: 1651.2, fy_px: 1651.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 80.4242617, lat_deg: 14.6237451, height_m: 17.0, yaw_deg: 276.2, pitch_deg: 4.6,
  fx_px: 1173.5, fy_px: 1173.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 80.4184489, lat_deg: 14.6200949, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: 80.4181798, lat_deg: 14.619615, height_m: 6.8}
