# Generated site 38 (seed 2): estuary harbour, coast facing 133 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-038
description: 'Generated site 38 (seed 2): estuary harbour, coast facing 133 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 64.8046449, lat_deg: 14.9519968}
land_file: gen-s2-038_land.geojson
domain: {lon_min_deg: 64.7957271, lat_min_deg: 14.9421018, lon_max_deg: 64.8135634, lat_max_deg: 14.9618914}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 147.1
    points:
    - [64.8051852, 14.9526106]
    - [64.7731188, 14.9814983]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 64.806584, lat_deg: 14.9586545, height_m: 29.2, yaw_deg: 156.9, pitch_deg: 5.8,
  fx_px: 669.7, fy_px: 669.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 64.8055513, lat_deg: 14.957836, height_m: 9.6, yaw_deg: 138.1, pitch_deg: 2.9,
  fx_px: 469.8, fy_px: 469.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 64.7989606, lat_deg: 14.9504702, height_m: 26.4, yaw_deg: 112.6, pitch_deg: 1.4,
  fx_px: 1967.5, fy_px: 1967.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 64.8054865, lat_deg: 14.9532324, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 64.8014399, lat_deg: 14.9549737, height_m: 7.0}
