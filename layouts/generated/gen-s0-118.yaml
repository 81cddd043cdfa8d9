# Generated site 118 (seed 0): estuary harbour, coast facing 355 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-118
description: 'Generated site 118 (seed 0): estuary harbour, coast facing 355 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 170.6951353, lat_deg: 34.0751155}
land_file: gen-s0-118_land.geojson
domain: {lon_min_deg: 170.6822387, lat_min_deg: 34.0657052, lon_max_deg: 170.7080347, lat_max_deg: 34.0845246}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.0
    points:
    - [170.6962977, 34.0744985]
    - [170.7007755, 34.028528]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 170.6988215, lat_deg: 34.07118, height_m: 22.4, yaw_deg: 6.3, pitch_deg: 2.3,
  fx_px: 576.7, fy_px: 576.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 170.6981777, lat_deg: 34.0710469, height_m: 24.4, yaw_deg: 6.7, pitch_deg: 4.8,
  fx_px: 1584.3, fy_px: 1584.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 170.6950234, lat_deg: 34.0742044, height_m: 6.8}
