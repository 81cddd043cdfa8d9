# Generated site 19 (seed 0): estuary harbour, coast facing 27 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-019
description: 'Generated site 19 (seed 0): estuary harbour, coast facing 27 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 33.3039352, lat_deg: -38.7803056}
land_file: gen-s0-019_land.geojson
domain: {lon_min_deg: 33.2922519, lat_min_deg: -38.7870767, lon_max_deg: 33.3156162, lat_max_deg: -38.7735333}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 191.1
    points:
    - [33.303577, -38.7804493]
    - [33.2802552, -38.8157756]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 33.2980704, lat_deg: -38.7819418, height_m: 11.7, yaw_deg: 36.3, pitch_deg: 1.6,
  fx_px: 1476.5, fy_px: 1476.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 33.3002083, lat_deg: -38.7831055, height_m: 24.6, yaw_deg: 356.2, pitch_deg: 6.0,
  fx_px: 674.8, fy_px: 674.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 33.3022455, lat_deg: -38.7801442, height_m: 6.7}
