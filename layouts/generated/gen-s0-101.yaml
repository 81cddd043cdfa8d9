# Generated site 101 (seed 0): basin harbour, coast facing 146 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-101
description: 'Generated site 101 (seed 0): basin harbour, coast facing 146 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -146.5413679, lat_deg: -23.3325593}
land_file: gen-s0-101_land.geojson
domain: {lon_min_deg: -146.5503024, lat_min_deg: -23.3421357, lon_max_deg: -146.5324347, lat_max_deg: -23.3229824}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 348.4
    points:
    - [-146.5426452, -23.3332889]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -146.5458591, lat_deg: -23.3324596, height_m: 9.4, yaw_deg: 133.3, pitch_deg: 2.4,
  fx_px: 1343.6, fy_px: 1343.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -146.5380732, lat_deg: -23.3277753, height_m: 8.2, yaw_deg: 125.7, pitch_deg: 3.4,
  fx_px: 1474.6, fy_px: 1474.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -146.548099, lat_deg: -23.3341896, height_m: 8.9, yaw_deg: 169.6, pitch_deg: 5.2,
  fx_px: 2059.8, fy_px: 2059.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -146.5384633, lat_deg: -23.3281532, height_m: 34.3, yaw_deg: 172.9, pitch_deg: 5.8,
  fx_px: 717.7, fy_px: 717.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -146.5396428, lat_deg: -23.3338046, height_m: 7.1}
