# Generated site 36 (seed 0): estuary harbour, coast facing 178 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-036
description: 'Generated site 36 (seed 0): estuary harbour, coast facing 178 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 11.7884878, lat_deg: -49.444731}
land_file: gen-s0-036_land.geojson
domain: {lon_min_deg: 11.7712694, lat_min_deg: -49.4515157, lon_max_deg: 11.8057015, lat_max_deg: -49.4379438}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.8
    points:
    - [11.7868121, -49.4450319]
    - [11.7847927, -49.3984008]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 11.7953905, lat_deg: -49.4434654, height_m: 32.4, yaw_deg: 152.1, pitch_deg: 1.0,
  fx_px: 560.4, fy_px: 560.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 11.781903, lat_deg: -49.4432053, height_m: 22.7, yaw_deg: 183.5, pitch_deg: 6.8,
  fx_px: 1148.9, fy_px: 1148.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 11.7957304, lat_deg: -49.4434374, height_m: 18.9, yaw_deg: 170.1, pitch_deg: 3.0,
  fx_px: 1419.0, fy_px: 1419.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 11.7904891, lat_deg: -49.443816, height_m: 24.3, yaw_deg: 181.1, pitch_deg: 7.7,
  fx_px: 2228.7, fy_px: 2228.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 11.7848893, lat_deg: -49.4419695, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: 11.78847, lat_deg: -49.4447945, height_m: 4.8}
