# Generated site 137 (seed 0): estuary harbour, coast facing 231 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-137
description: 'Generated site 137 (seed 0): estuary harbour, coast facing 231 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -31.6862841, lat_deg: 28.5515198}
land_file: gen-s0-137_land.geojson
domain: {lon_min_deg: -31.6964993, lat_min_deg: 28.5425526, lon_max_deg: -31.6760671, lat_max_deg: 28.5604862}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 181.5
    points:
    - [-31.6873213, 28.5511743]
    - [-31.6527643, 28.5759081]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -31.6823517, lat_deg: 28.551263, height_m: 26.8, yaw_deg: 208.4, pitch_deg: 5.8,
  fx_px: 694.4, fy_px: 694.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -31.6805886, lat_deg: 28.5493245, height_m: 22.8, yaw_deg: 217.1, pitch_deg: 4.2,
  fx_px: 1207.3, fy_px: 1207.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -31.6864409, lat_deg: 28.5505452, height_m: 5.4}
