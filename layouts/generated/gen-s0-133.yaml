# Generated site 133 (seed 0): estuary harbour, coast facing 334 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-133
description: 'Generated site 133 (seed 0): estuary harbour, coast facing 334 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 118.0294591, lat_deg: 24.003784}
land_file: gen-s0-133_land.geojson
domain: {lon_min_deg: 118.0178861, lat_min_deg: 23.9969049, lon_max_deg: 118.0410333, lat_max_deg: 24.0106621}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 170.8
    points:
    - [118.0287455, 24.0038459]
    - [118.0508268, 23.9628761]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 118.028998, lat_deg: 24.000404, height_m: 12.6, yaw_deg: 319.2, pitch_deg: 3.0,
  fx_px: 669.5, fy_px: 669.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 118.0319166, lat_deg: 24.0016385, height_m: 28.6, yaw_deg: 354.5, pitch_deg: 2.1,
  fx_px: 605.2, fy_px: 605.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 118.0318726, lat_deg: 24.0001984, height_m: 8.0}
