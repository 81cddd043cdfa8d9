# Generated site 31 (seed 2): basin harbour, coast facing 241 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-031
description: 'Generated site 31 (seed 2): basin harbour, coast facing 241 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -67.1319262, lat_deg: -47.3819034}
land_file: gen-s2-031_land.geojson
domain: {lon_min_deg: -67.1471986, lat_min_deg: -47.3911507, lon_max_deg: -67.1166592, lat_max_deg: -47.3726541}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 316.3
    points:
    - [-67.1327376, -47.3798482]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -67.1335277, lat_deg: -47.375964, height_m: 28.5, yaw_deg: 208.6, pitch_deg: 4.4,
  fx_px: 1658.1, fy_px: 1658.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -67.1313096, lat_deg: -47.3785985, height_m: 15.1, yaw_deg: 231.0, pitch_deg: 3.6,
  fx_px: 699.2, fy_px: 699.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -67.1252815, lat_deg: -47.3863337, height_m: 30.5, yaw_deg: 274.6, pitch_deg: 3.2,
  fx_px: 1634.9, fy_px: 1634.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -67.1335809, lat_deg: -47.3822899, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -67.1339113, lat_deg: -47.3819526, height_m: 4.8}
