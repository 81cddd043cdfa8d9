# Generated site 98 (seed 0): estuary harbour, coast facing 344 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-098
description: 'Generated site 98 (seed 0): estuary harbour, coast facing 344 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -117.1532858, lat_deg: -53.6169512}
land_file: gen-s0-098_land.geojson
domain: {lon_min_deg: -117.1702671, lat_min_deg: -53.62484, lon_max_deg: -117.1363109, lat_max_deg: -53.60906}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 172.7
    points:
    - [-117.1507118, -53.619262]
    - [-117.1314918, -53.6596807]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -117.1425392, lat_deg: -53.6191698, height_m: 32.9, yaw_deg: 358.7, pitch_deg: 2.3,
  fx_px: 493.3, fy_px: 493.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -117.1530904, lat_deg: -53.6214416, height_m: 12.5, yaw_deg: 338.4, pitch_deg: 6.2,
  fx_px: 755.9, fy_px: 755.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -117.1610842, lat_deg: -53.6224506, height_m: 23.7, yaw_deg: 353.7, pitch_deg: 1.0,
  fx_px: 464.9, fy_px: 464.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -117.157201, lat_deg: -53.6219937, height_m: 20.3, yaw_deg: 6.6, pitch_deg: 5.1,
  fx_px: 1507.0, fy_px: 1507.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -117.1524376, lat_deg: -53.6212667, height_m: 9.6, yaw_deg: 6.7, pitch_deg: 4.2,
  fx_px: 744.2, fy_px: 744.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -117.1491786, lat_deg: -53.6192193, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -117.1520559, lat_deg: -53.6197025, height_m: 4.8}
