# Generated site 62 (seed 2): open harbour, coast facing 259 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-062
description: 'Generated site 62 (seed 2): open harbour, coast facing 259 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 160.0964953, lat_deg: -48.5281639}
land_file: gen-s2-062_land.geojson
domain: {lon_min_deg: 160.0804141, lat_min_deg: -48.5375844, lon_max_deg: 160.1125705, lat_max_deg: -48.518741}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.2
    points:
    - [160.0970219, -48.5261923]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 160.098747, lat_deg: -48.5295663, height_m: 19.1, yaw_deg: 249.1, pitch_deg: 6.9,
  fx_px: 2267.2, fy_px: 2267.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 160.0978655, lat_deg: -48.5247928, height_m: 12.4, yaw_deg: 234.7, pitch_deg: 2.0,
  fx_px: 1260.0, fy_px: 1260.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 160.0968674, lat_deg: -48.5222293, height_m: 10.5, yaw_deg: 251.4, pitch_deg: 2.0,
  fx_px: 455.6, fy_px: 455.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 160.0984978, lat_deg: -48.5265479, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: 160.0958767, lat_deg: -48.5263431, height_m: 5.1}
