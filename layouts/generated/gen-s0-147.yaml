# Generated site 147 (seed 0): estuary harbour, coast facing 295 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-147
description: 'Generated site 147 (seed 0): estuary harbour, coast facing 295 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 166.1304932, lat_deg: -41.5176067}
land_file: gen-s0-147_land.geojson
domain: {lon_min_deg: 166.1170619, lat_min_deg: -41.5272601, lon_max_deg: 166.1439205, lat_max_deg: -41.5079517}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 142.7
    points:
    - [166.1340893, -41.5161305]
    - [166.1857189, -41.5341111]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 166.1349432, lat_deg: -41.5192815, height_m: 30.9, yaw_deg: 290.6, pitch_deg: 2.0,
  fx_px: 1403.9, fy_px: 1403.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 166.1394496, lat_deg: -41.5122004, height_m: 34.9, yaw_deg: 312.7, pitch_deg: 2.0,
  fx_px: 1614.6, fy_px: 1614.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 166.1388793, lat_deg: -41.5129718, height_m: 26.0, yaw_deg: 309.6, pitch_deg: 7.2,
  fx_px: 1381.1, fy_px: 1381.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 166.1389964, lat_deg: -41.5170698, height_m: 4.5}
