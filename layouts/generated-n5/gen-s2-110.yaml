# Generated site 110 (seed 2): estuary harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-110
description: 'Generated site 110 (seed 2): estuary harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -162.6598227, lat_deg: -26.4739797}
land_file: gen-s2-110_land.geojson
domain: {lon_min_deg: -162.6693078, lat_min_deg: -26.4817062, lon_max_deg: -162.6503389, lat_max_deg: -26.4662526}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 196.6
    points:
    - [-162.6609253, -26.474023]
    - [-162.6811052, -26.5053956]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -162.6676614, lat_deg: -26.4734597, height_m: 20.3, yaw_deg: 53.9, pitch_deg: 4.6,
  fx_px: 2366.3, fy_px: 2366.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -162.6610883, lat_deg: -26.4774552, height_m: 34.2, yaw_deg: 359.5, pitch_deg: 1.1,
  fx_px: 2622.7, fy_px: 2622.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -162.6659725, lat_deg: -26.4739173, height_m: 24.8, yaw_deg: 16.9, pitch_deg: 7.6,
  fx_px: 632.9, fy_px: 632.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -162.6617089, lat_deg: -26.4776123, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: -162.6621157, lat_deg: -26.4736429, height_m: 7.7}
