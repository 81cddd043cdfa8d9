# Generated site 4 (seed 2): open harbour, coast facing 223 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-004
description: 'Generated site 4 (seed 2): open harbour, coast facing 223 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 54.7704252, lat_deg: -20.5457521}
land_file: gen-s2-004_land.geojson
domain: {lon_min_deg: 54.7581599, lat_min_deg: -20.5542121, lon_max_deg: 54.782689, lat_max_deg: -20.5372913}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 227.7
    points:
    - [54.7715557, -20.5445026]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 54.7674819, lat_deg: -20.5400698, height_m: 10.8, yaw_deg: 250.1, pitch_deg: 4.4,
  fx_px: 503.4, fy_px: 503.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 54.7661451, lat_deg: -20.5386273, height_m: 18.4, yaw_deg: 189.0, pitch_deg: 7.4,
  fx_px: 1718.6, fy_px: 1718.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 54.7745328, lat_deg: -20.5464242, height_m: 30.4, yaw_deg: 223.6, pitch_deg: 3.5,
  fx_px: 1382.3, fy_px: 1382.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 54.7725514, lat_deg: -20.5443005, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 54.7710634, lat_deg: -20.5449922, height_m: 6.1}
