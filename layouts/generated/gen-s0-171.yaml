# Generated site 171 (seed 0): open harbour, coast facing 291 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-171
description: 'Generated site 171 (seed 0): open harbour, coast facing 291 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 4.5238858, lat_deg: -46.9364091}
land_file: gen-s0-171_land.geojson
domain: {lon_min_deg: 4.509239, lat_min_deg: -46.9459962, lon_max_deg: 4.5385273, lat_max_deg: -46.9268202}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 217.1
    points:
    - [4.5262129, -46.9366968]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 4.5237693, lat_deg: -46.9416809, height_m: 23.1, yaw_deg: 313.9, pitch_deg: 1.8,
  fx_px: 701.7, fy_px: 701.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 4.5297298, lat_deg: -46.9322781, height_m: 14.7, yaw_deg: 322.1, pitch_deg: 5.7,
  fx_px: 611.2, fy_px: 611.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 4.529606, lat_deg: -46.9321201, height_m: 30.3, yaw_deg: 294.8, pitch_deg: 1.7,
  fx_px: 1785.9, fy_px: 1785.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 4.5254533, lat_deg: -46.9396369, height_m: 23.2, yaw_deg: 282.5, pitch_deg: 4.8,
  fx_px: 1770.3, fy_px: 1770.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 4.5268797, lat_deg: -46.9374473, height_m: 6.0}
