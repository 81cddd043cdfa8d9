# Generated site 123 (seed 0): estuary harbour, coast facing 217 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-123
description: 'Generated site 123 (seed 0): estuary harbour, coast facing 217 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 78.6816155, lat_deg: 5.6275559}
land_file: gen-s0-123_land.geojson
domain: {lon_min_deg: 78.6700467, lat_min_deg: 5.6189579, lon_max_deg: 78.6931845, lat_max_deg: 5.6361537}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.7
    points:
    - [78.6786341, 5.6272588]
    - [78.7085249, 5.6665109]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 78.6887534, lat_deg: 5.6236788, height_m: 18.4, yaw_deg: 243.9, pitch_deg: 3.3,
  fx_px: 1782.1, fy_px: 1782.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 78.6845122, lat_deg: 5.6278841, height_m: 33.0, yaw_deg: 209.4, pitch_deg: 7.3,
  fx_px: 695.7, fy_px: 695.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 78.6819302, lat_deg: 5.6290617, height_m: 33.9, yaw_deg: 221.3, pitch_deg: 5.3,
  fx_px: 656.4, fy_px: 656.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 78.6796303, lat_deg: 5.6267591, height_m: 4.5}
