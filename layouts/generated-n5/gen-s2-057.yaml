# Generated site 57 (seed 2): estuary harbour, coast facing 272 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-057
description: 'Generated site 57 (seed 2): estuary harbour, coast facing 272 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 159.4470848, lat_deg: -32.030008}
land_file: gen-s2-057_land.geojson
domain: {lon_min_deg: 159.4341436, lat_min_deg: -32.0368311, lon_max_deg: 159.4600241, lat_max_deg: -32.0231836}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 205.0
    points:
    - [159.4499999, -32.0315785]
    - [159.5037363, -32.0330179]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 159.4521971, lat_deg: -32.0333275, height_m: 34.1, yaw_deg: 251.4, pitch_deg: 7.1,
  fx_px: 699.3, fy_px: 699.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 159.4520699, lat_deg: -32.0270547, height_m: 13.2, yaw_deg: 278.6, pitch_deg: 7.6,
  fx_px: 2043.5, fy_px: 2043.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 159.4520232, lat_deg: -32.0288616, height_m: 25.2, yaw_deg: 249.8, pitch_deg: 3.4,
  fx_px: 599.1, fy_px: 599.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 159.4536336, lat_deg: -32.0304136, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: 159.4502873, lat_deg: -32.0304007, height_m: 5.6}
