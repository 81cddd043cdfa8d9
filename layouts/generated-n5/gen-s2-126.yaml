# Generated site 126 (seed 2): open harbour, coast facing 184 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-126
description: 'Generated site 126 (seed 2): open harbour, coast facing 184 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 146.153335, lat_deg: 36.574845}
land_file: gen-s2-126_land.geojson
domain: {lon_min_deg: 146.1426361, lat_min_deg: 36.5668767, lon_max_deg: 146.1640361, lat_max_deg: 36.5828123}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 240.9
    points:
    - [146.1536572, 36.5752025]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 146.1477423, lat_deg: 36.5767701, height_m: 22.3, yaw_deg: 194.1, pitch_deg: 4.0,
  fx_px: 1179.7, fy_px: 1179.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 146.1588251, lat_deg: 36.5763283, height_m: 32.2, yaw_deg: 164.3, pitch_deg: 3.6,
  fx_px: 2097.2, fy_px: 2097.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 146.1554825, lat_deg: 36.5759471, height_m: 30.5, yaw_deg: 215.2, pitch_deg: 4.9,
  fx_px: 1345.3, fy_px: 1345.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 146.154411, lat_deg: 36.5760682, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: 146.1535829, lat_deg: 36.5744127, height_m: 5.0}
