# Generated site 6 (seed 0): estuary harbour, coast facing 226 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-006
description: 'Generated site 6 (seed 0): estuary harbour, coast facing 226 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -103.2137495, lat_deg: 27.4510731}
land_file: gen-s0-006_land.geojson
domain: {lon_min_deg: -103.2250618, lat_min_deg: 27.4428312, lon_max_deg: -103.2024356, lat_max_deg: 27.4593141}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 144.3
    points:
    - [-103.2147589, 27.452043]
    - [-103.1807738, 27.4817332]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -103.2080179, lat_deg: 27.4489639, height_m: 32.8, yaw_deg: 191.8, pitch_deg: 6.8,
  fx_px: 1250.3, fy_px: 1250.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -103.2108662, lat_deg: 27.4513482, height_m: 34.0, yaw_deg: 218.8, pitch_deg: 6.0,
  fx_px: 476.5, fy_px: 476.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -103.2121694, lat_deg: 27.4527644, height_m: 14.0, yaw_deg: 231.6, pitch_deg: 6.0,
  fx_px: 750.4, fy_px: 750.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -103.2164044, lat_deg: 27.456517, height_m: 8.8, yaw_deg: 233.3, pitch_deg: 2.8,
  fx_px: 448.8, fy_px: 448.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -103.2125856, lat_deg: 27.4549443, height_m: 7.3}
