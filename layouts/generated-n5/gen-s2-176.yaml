# Generated site 176 (seed 2): open harbour, coast facing 90 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-176
description: 'Generated site 176 (seed 2): open harbour, coast facing 90 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 38.4249032, lat_deg: 59.2267272}
land_file: gen-s2-176_land.geojson
domain: {lon_min_deg: 38.4045298, lat_min_deg: 59.2200696, lon_max_deg: 38.4452845, lat_max_deg: 59.2333815}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 235.3
    points:
    - [38.4217116, 59.2247311]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 38.4194743, lat_deg: 59.2307362, height_m: 20.9, yaw_deg: 109.5, pitch_deg: 4.1,
  fx_px: 1324.7, fy_px: 1324.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 38.4193892, lat_deg: 59.2284119, height_m: 22.2, yaw_deg: 56.3, pitch_deg: 2.6,
  fx_px: 1239.7, fy_px: 1239.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 38.4204456, lat_deg: 59.2232624, height_m: 29.1, yaw_deg: 94.8, pitch_deg: 5.0,
  fx_px: 1958.1, fy_px: 1958.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 38.4200364, lat_deg: 59.2252643, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: 38.4231525, lat_deg: 59.2247358, height_m: 7.5}
