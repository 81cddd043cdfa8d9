# Generated site 160 (seed 2): estuary harbour, coast facing 141 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-160
description: 'Generated site 160 (seed 2): estuary harbour, coast facing 141 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 131.988547, lat_deg: -41.967821}
land_file: gen-s2-160_land.geojson
domain: {lon_min_deg: 131.9736963, lat_min_deg: -41.9747242, lon_max_deg: 132.0033944, lat_max_deg: -41.9609158}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 189.9
    points:
    - [131.9919718, -41.9669852]
    - [131.9523182, -41.9303204]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 131.9808838, lat_deg: -41.9710816, height_m: 30.9, yaw_deg: 122.4, pitch_deg: 3.2,
  fx_px: 535.3, fy_px: 535.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 131.9939972, lat_deg: -41.9629433, height_m: 29.3, yaw_deg: 139.1, pitch_deg: 5.5,
  fx_px: 1161.5, fy_px: 1161.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 131.9809388, lat_deg: -41.9708978, height_m: 23.4, yaw_deg: 130.5, pitch_deg: 2.2,
  fx_px: 1414.2, fy_px: 1414.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 131.9907186, lat_deg: -41.9674745, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 131.9873082, lat_deg: -41.9644661, height_m: 7.4}
