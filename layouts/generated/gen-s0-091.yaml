# Generated site 91 (seed 0): open harbour, coast facing 299 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-091
description: 'Generated site 91 (seed 0): open harbour, coast facing 299 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -136.2765124, lat_deg: -12.8881582}
land_file: gen-s0-091_land.geojson
domain: {lon_min_deg: -136.2868309, lat_min_deg: -12.8951596, lon_max_deg: -136.2661944, lat_max_deg: -12.8811564}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 228.0
    points:
    - [-136.2744589, -12.8872223]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -136.2724725, lat_deg: -12.8856818, height_m: 15.0, yaw_deg: 329.1, pitch_deg: 5.0,
  fx_px: 1662.4, fy_px: 1662.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -136.2725875, lat_deg: -12.8858815, height_m: 32.8, yaw_deg: 310.5, pitch_deg: 6.4,
  fx_px: 1211.2, fy_px: 1211.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -136.2750614, lat_deg: -12.8868905, height_m: 5.8}
