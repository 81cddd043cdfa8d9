# Generated site 58 (seed 0): open harbour, coast facing 219 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-058
description: 'Generated site 58 (seed 0): open harbour, coast facing 219 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 38.0036983, lat_deg: -38.1007982}
land_file: gen-s0-058_land.geojson
domain: {lon_min_deg: 37.9891799, lat_min_deg: -38.1094331, lon_max_deg: 38.0182134, lat_max_deg: -38.0921615}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 200.7
    points:
    - [38.0021861, -38.0960943]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 38.0094981, lat_deg: -38.1001563, height_m: 11.2, yaw_deg: 237.4, pitch_deg: 1.6,
  fx_px: 2031.0, fy_px: 2031.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 38.0030955, lat_deg: -38.0966566, height_m: 25.6, yaw_deg: 219.3, pitch_deg: 2.6,
  fx_px: 1501.5, fy_px: 1501.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 38.007761, lat_deg: -38.0986429, height_m: 9.1, yaw_deg: 223.7, pitch_deg: 4.3,
  fx_px: 2146.3, fy_px: 2146.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 38.0129648, lat_deg: -38.1019534, height_m: 19.6, yaw_deg: 231.9, pitch_deg: 5.7,
  fx_px: 1693.5, fy_px: 1693.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 38.0031531, lat_deg: -38.0960105, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 38.0018436, lat_deg: -38.0964278, height_m: 4.8}
