# Generated site 5 (seed 0): open harbour, coast facing 220 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-005
description: 'Generated site 5 (seed 0): open harbour, coast facing 220 deg, 4 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 17.1896617, lat_deg: -10.6274235}
land_file: gen-s0-005_land.geojson
domain: {lon_min_deg: 17.1800879, lat_min_deg: -10.6342518, lon_max_deg: 17.199235, lat_max_deg: -10.6205948}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 270.0
    points:
    - [17.1942115, -10.6267647]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 17.1951534, lat_deg: -10.6258388, height_m: 9.5, yaw_deg: 185.8, pitch_deg: 4.7,
  fx_px: 579.5, fy_px: 579.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 17.191806, lat_deg: -10.6237222, height_m: 24.4, yaw_deg: 234.4, pitch_deg: 6.7,
  fx_px: 1310.0, fy_px: 1310.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 17.1917634, lat_deg: -10.6237939, height_m: 14.4, yaw_deg: 229.0, pitch_deg: 5.5,
  fx_px: 2205.7, fy_px: 2205.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 17.1894726, lat_deg: -10.6218863, height_m: 14.3, yaw_deg: 218.1, pitch_deg: 6.0,
  fx_px: 569.5, fy_px: 569.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 17.1935195, lat_deg: -10.6275707, height_m: 7.2}
