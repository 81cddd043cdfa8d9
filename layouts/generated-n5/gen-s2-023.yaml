# Generated site 23 (seed 2): open harbour, coast facing 126 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-023
description: 'Generated site 23 (seed 2): open harbour, coast facing 126 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 13.5402554, lat_deg: 13.0142734}
land_file: gen-s2-023_land.geojson
domain: {lon_min_deg: 13.5302039, lat_min_deg: 13.0052547, lon_max_deg: 13.5503078, lat_max_deg: 13.0232916}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 224.4
    points:
    - [13.5392376, 13.0171089]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 13.536189, lat_deg: 13.0127244, height_m: 19.1, yaw_deg: 135.1, pitch_deg: 7.2,
  fx_px: 730.7, fy_px: 730.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 13.5353485, lat_deg: 13.0115708, height_m: 9.0, yaw_deg: 94.6, pitch_deg: 6.9,
  fx_px: 649.5, fy_px: 649.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 13.5338558, lat_deg: 13.0100993, height_m: 12.7, yaw_deg: 97.7, pitch_deg: 4.8,
  fx_px: 714.2, fy_px: 714.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 13.5389257, lat_deg: 13.0179937, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: 13.5397734, lat_deg: 13.0167337, height_m: 6.8}
