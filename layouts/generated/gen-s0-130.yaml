# Generated site 130 (seed 0): estuary harbour, coast facing 187 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-130
description: 'Generated site 130 (seed 0): estuary harbour, coast facing 187 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -0.9105165, lat_deg: -39.8067888}
land_file: gen-s0-130_land.geojson
domain: {lon_min_deg: -0.9246191, lat_min_deg: -39.8163662, lon_max_deg: -0.8964178, lat_max_deg: -39.7972097}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 197.5
    points:
    - [-0.9118692, -39.8047296]
    - [-0.9042906, -39.7587987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -0.9086054, lat_deg: -39.8025329, height_m: 27.7, yaw_deg: 198.8, pitch_deg: 5.4,
  fx_px: 690.8, fy_px: 690.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -0.9008816, lat_deg: -39.8031422, height_m: 11.9, yaw_deg: 181.8, pitch_deg: 5.6,
  fx_px: 1176.5, fy_px: 1176.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -0.9018302, lat_deg: -39.8033357, height_m: 9.6, yaw_deg: 176.5, pitch_deg: 6.0,
  fx_px: 670.0, fy_px: 670.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -0.9174915, lat_deg: -39.8020403, height_m: 28.1, yaw_deg: 159.6, pitch_deg: 2.1,
  fx_px: 1652.5, fy_px: 1652.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -0.9131192, lat_deg: -39.8017814, height_m: 21.2, yaw_deg: 197.5, pitch_deg: 1.7,
  fx_px: 617.0, fy_px: 617.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -0.9075553, lat_deg: -39.8028884, height_m: 13.8, yaw_deg: 199.2, pitch_deg: 4.0,
  fx_px: 1173.2, fy_px: 1173.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -0.9104091, lat_deg: -39.8046642, height_m: 5.2}
