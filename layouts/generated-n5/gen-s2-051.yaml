# Generated site 51 (seed 2): basin harbour, coast facing 45 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-051
description: 'Generated site 51 (seed 2): basin harbour, coast facing 45 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 2.9148817, lat_deg: -38.2448785}
land_file: gen-s2-051_land.geojson
domain: {lon_min_deg: 2.9030458, lat_min_deg: -38.2516675, lon_max_deg: 2.9267153, lat_max_deg: -38.2380883}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 252.7
    points:
    - [2.9108421, -38.245692]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 2.9156163, lat_deg: -38.2511691, height_m: 15.7, yaw_deg: 70.2, pitch_deg: 1.1,
  fx_px: 1720.0, fy_px: 1720.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 2.9135179, lat_deg: -38.2491353, height_m: 23.3, yaw_deg: 69.8, pitch_deg: 3.9,
  fx_px: 2602.1, fy_px: 2602.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 2.9052904, lat_deg: -38.242909, height_m: 15.6, yaw_deg: 34.1, pitch_deg: 3.9,
  fx_px: 1537.4, fy_px: 1537.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 2.9107935, lat_deg: -38.2437476, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 2.9111851, lat_deg: -38.2440056, height_m: 5.0}
