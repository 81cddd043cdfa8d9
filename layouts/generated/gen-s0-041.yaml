# Generated site 41 (seed 0): estuary harbour, coast facing 83 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-041
description: 'Generated site 41 (seed 0): estuary harbour, coast facing 83 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 115.6037437, lat_deg: 22.3267716}
land_file: gen-s0-041_land.geojson
domain: {lon_min_deg: 115.5944641, lat_min_deg: 22.3184453, lon_max_deg: 115.6130243, lat_max_deg: 22.3350974}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.1
    points:
    - [115.605386, 22.3229283]
    - [115.5653417, 22.3185155]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 115.6016009, lat_deg: 22.3285413, height_m: 26.5, yaw_deg: 50.8, pitch_deg: 4.1,
  fx_px: 655.0, fy_px: 655.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 115.6007297, lat_deg: 22.3252011, height_m: 19.3, yaw_deg: 74.2, pitch_deg: 2.8,
  fx_px: 541.6, fy_px: 541.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 115.6019757, lat_deg: 22.3213123, height_m: 32.7, yaw_deg: 49.0, pitch_deg: 5.2,
  fx_px: 491.9, fy_px: 491.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 115.6050258, lat_deg: 22.3239932, height_m: 5.5}
