# Generated site 181 (seed 2): estuary harbour, coast facing 19 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-181
description: 'Generated site 181 (seed 2): estuary harbour, coast facing 19 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -112.9064688, lat_deg: 36.2647147}
land_file: gen-s2-181_land.geojson
domain: {lon_min_deg: -112.9197451, lat_min_deg: 36.2575127, lon_max_deg: -112.8931901, lat_max_deg: 36.2719152}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 187.7
    points:
    - [-112.9055312, 36.263015]
    - [-112.9235259, 36.2201724]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -112.9107381, lat_deg: 36.262264, height_m: 24.0, yaw_deg: 345.5, pitch_deg: 3.6,
  fx_px: 493.5, fy_px: 493.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -112.9109879, lat_deg: 36.2622848, height_m: 17.1, yaw_deg: 348.2, pitch_deg: 4.7,
  fx_px: 1620.9, fy_px: 1620.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -112.9078211, lat_deg: 36.2608265, height_m: 25.9, yaw_deg: 1.0, pitch_deg: 7.7,
  fx_px: 2548.9, fy_px: 2548.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -112.9068159, lat_deg: 36.2631501, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -112.9044115, lat_deg: 36.2624874, height_m: 5.3}
