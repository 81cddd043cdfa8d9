# Generated site 101 (seed 1): open harbour, coast facing 355 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-101
description: 'Generated site 101 (seed 1): open harbour, coast facing 355 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 56.803589, lat_deg: -5.0336091}
land_file: gen-s1-101_land.geojson
domain: {lon_min_deg: 56.7945205, lat_min_deg: -5.0408878, lon_max_deg: 56.8126574, lat_max_deg: -5.0263303}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 217.0
    points:
    - [56.8060942, -5.0340533]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 56.7991077, lat_deg: -5.0352565, height_m: 15.5, yaw_deg: 20.3, pitch_deg: 3.5,
  fx_px: 2326.2, fy_px: 2326.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 56.7990842, lat_deg: -5.0353277, height_m: 17.1, yaw_deg: 28.8, pitch_deg: 3.4,
  fx_px: 2331.4, fy_px: 2331.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 56.799028, lat_deg: -5.0355426, height_m: 17.9, yaw_deg: 23.5, pitch_deg: 4.3,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 56.7991617, lat_deg: -5.0353483, height_m: 18.1, yaw_deg: 11.4, pitch_deg: 3.9,
  fx_px: 2622.9, fy_px: 2622.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 56.8019484, lat_deg: -5.0351657, height_m: 12.9, yaw_deg: 337.0, pitch_deg: 6.5,
  fx_px: 2628.1, fy_px: 2628.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 56.8012121, lat_deg: -5.0353408, height_m: 23.1, yaw_deg: 29.5, pitch_deg: 1.2,
  fx_px: 2328.1, fy_px: 2328.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 56.8030452, lat_deg: -5.0351949, height_m: 11.9, yaw_deg: 353.9, pitch_deg: 5.6,
  fx_px: 2299.6, fy_px: 2299.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 56.7982833, lat_deg: -5.0355001, height_m: 29.2, yaw_deg: 349.0, pitch_deg: 6.4,
  fx_px: 1598.4, fy_px: 1598.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 56.8060393, lat_deg: -5.033477, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 56.8056216, lat_deg: -5.0347983, height_m: 7.5}
- {type: lidar, name: lidar_3, lon_deg: 56.8053705, lat_deg: -5.0348686, height_m: 7.0}
