# Generated site 23 (seed 0): estuary harbour, coast facing 15 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-023
description: 'Generated site 23 (seed 0): estuary harbour, coast facing 15 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -61.8102401, lat_deg: -52.4612698}
land_file: gen-s0-023_land.geojson
domain: {lon_min_deg: -61.827391, lat_min_deg: -52.4694492, lon_max_deg: -61.7930955, lat_max_deg: -52.453088}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 160.7
    points:
    - [-61.8062615, -52.4611291]
    - [-61.8245991, -52.5039188]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -61.8171439, lat_deg: -52.4624223, height_m: 22.0, yaw_deg: 20.5, pitch_deg: 6.5,
  fx_px: 757.6, fy_px: 757.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -61.8113679, lat_deg: -52.4630266, height_m: 12.3, yaw_deg: 49.5, pitch_deg: 3.6,
  fx_px: 513.0, fy_px: 513.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -61.8057023, lat_deg: -52.4638335, height_m: 16.3, yaw_deg: 30.1, pitch_deg: 3.7,
  fx_px: 1332.9, fy_px: 1332.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -61.814222, lat_deg: -52.462847, height_m: 23.3, yaw_deg: 26.6, pitch_deg: 7.0,
  fx_px: 1298.9, fy_px: 1298.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -61.8191915, lat_deg: -52.4619742, height_m: 19.9, yaw_deg: 340.7, pitch_deg: 6.3,
  fx_px: 1377.9, fy_px: 1377.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -61.8064236, lat_deg: -52.4649083, height_m: 7.8}
