# Generated site 160 (seed 0): estuary harbour, coast facing 73 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-160
description: 'Generated site 160 (seed 0): estuary harbour, coast facing 73 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 108.7014911, lat_deg: -24.8255404}
land_file: gen-s0-160_land.geojson
domain: {lon_min_deg: 108.6896716, lat_min_deg: -24.8332709, lon_max_deg: 108.7133092, lat_max_deg: -24.817809}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 160.8
    points:
    - [108.6995138, -24.8232465]
    - [108.6520955, -24.8362328]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 108.6992127, lat_deg: -24.8284205, height_m: 18.9, yaw_deg: 83.4, pitch_deg: 2.9,
  fx_px: 503.2, fy_px: 503.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 108.6972209, lat_deg: -24.8253772, height_m: 29.3, yaw_deg: 50.6, pitch_deg: 3.9,
  fx_px: 553.8, fy_px: 553.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 108.698148, lat_deg: -24.8274395, height_m: 28.0, yaw_deg: 53.8, pitch_deg: 6.2,
  fx_px: 572.8, fy_px: 572.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 108.699478, lat_deg: -24.8291301, height_m: 19.4, yaw_deg: 96.4, pitch_deg: 7.2,
  fx_px: 642.3, fy_px: 642.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 108.6995414, lat_deg: -24.8240524, height_m: 6.9}
