# Generated site 114 (seed 2): estuary harbour, coast facing 62 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-114
description: 'Generated site 114 (seed 2): estuary harbour, coast facing 62 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -17.2663107, lat_deg: 30.6890938}
land_file: gen-s2-114_land.geojson
domain: {lon_min_deg: -17.2761307, lat_min_deg: 30.6817752, lon_max_deg: -17.2564892, lat_max_deg: 30.6964117}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 167.8
    points:
    - [-17.2670665, 30.6894841]
    - [-17.3037705, 30.6726086]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -17.2720665, lat_deg: 30.6933716, height_m: 21.8, yaw_deg: 42.6, pitch_deg: 1.3,
  fx_px: 2169.9, fy_px: 2169.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -17.2669457, lat_deg: 30.6850931, height_m: 8.1, yaw_deg: 81.3, pitch_deg: 7.2,
  fx_px: 605.7, fy_px: 605.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -17.2717053, lat_deg: 30.6925656, height_m: 26.1, yaw_deg: 96.2, pitch_deg: 3.6,
  fx_px: 2159.8, fy_px: 2159.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -17.2668177, lat_deg: 30.6886378, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: -17.2699706, lat_deg: 30.6870988, height_m: 4.8}
