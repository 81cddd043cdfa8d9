# Generated site 25 (seed 1): estuary harbour, coast facing 255 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-025
description: 'Generated site 25 (seed 1): estuary harbour, coast facing 255 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -41.8820882, lat_deg: 1.1432686}
land_file: gen-s1-025_land.geojson
domain: {lon_min_deg: -41.8904786, lat_min_deg: 1.1355772, lon_max_deg: -41.8736977, lat_max_deg: 1.1509601}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 144.3
    points:
    - [-41.883803, 1.1443753]
    - [-41.8482937, 1.1539861]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -41.8811558, lat_deg: 1.1486261, height_m: 13.2, yaw_deg: 285.6, pitch_deg: 1.4,
  fx_px: 583.2, fy_px: 583.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -41.8812311, lat_deg: 1.1483493, height_m: 14.6, yaw_deg: 281.8, pitch_deg: 1.0,
  fx_px: 613.7, fy_px: 613.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -41.8786911, lat_deg: 1.1382868, height_m: 18.0, yaw_deg: 262.2, pitch_deg: 1.4,
  fx_px: 658.3, fy_px: 658.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -41.8797021, lat_deg: 1.1427261, height_m: 10.4, yaw_deg: 241.6, pitch_deg: 1.3,
  fx_px: 517.8, fy_px: 517.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -41.8795877, lat_deg: 1.1462589, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -41.883436, lat_deg: 1.1438027, height_m: 5.8}
