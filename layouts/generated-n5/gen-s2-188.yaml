# Generated site 188 (seed 2): estuary harbour, coast facing 286 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-188
description: 'Generated site 188 (seed 2): estuary harbour, coast facing 286 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 146.1439413, lat_deg: 27.828896}
land_file: gen-s2-188_land.geojson
domain: {lon_min_deg: 146.1332096, lat_min_deg: 27.8220487, lon_max_deg: 146.1546744, lat_max_deg: 27.8357425}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 203.3
    points:
    - [146.1427022, 27.8259088]
    - [146.1867773, 27.8150264]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 146.1465186, lat_deg: 27.8287154, height_m: 8.9, yaw_deg: 312.8, pitch_deg: 4.7,
  fx_px: 1173.6, fy_px: 1173.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 146.1464536, lat_deg: 27.8280078, height_m: 15.7, yaw_deg: 277.0, pitch_deg: 3.1,
  fx_px: 613.6, fy_px: 613.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 146.1472965, lat_deg: 27.8315816, height_m: 23.0, yaw_deg: 285.1, pitch_deg: 4.0,
  fx_px: 638.6, fy_px: 638.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 146.1425785, lat_deg: 27.8247365, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: 146.1432757, lat_deg: 27.8269701, height_m: 8.0}
