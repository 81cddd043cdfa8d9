# Generated site 175 (seed 0): open harbour, coast facing 127 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-175
description: 'Generated site 175 (seed 0): open harbour, coast facing 127 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 123.2928151, lat_deg: -47.0127715}
land_file: gen-s0-175_land.geojson
domain: {lon_min_deg: 123.2805884, lat_min_deg: -47.0214848, lon_max_deg: 123.3050378, lat_max_deg: -47.0040568}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.2
    points:
    - [123.2931389, -47.0103101]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 123.2891997, lat_deg: -47.0126339, height_m: 14.9, yaw_deg: 133.6, pitch_deg: 2.5,
  fx_px: 653.6, fy_px: 653.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 123.2930857, lat_deg: -47.0088515, height_m: 31.1, yaw_deg: 94.7, pitch_deg: 2.2,
  fx_px: 1900.9, fy_px: 1900.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 123.2963637, lat_deg: -47.0058843, height_m: 14.8, yaw_deg: 161.2, pitch_deg: 7.6,
  fx_px: 1750.1, fy_px: 1750.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 123.292232, lat_deg: -47.0091706, height_m: 6.1}
