# Generated site 66 (seed 2): open harbour, coast facing 148 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-066
description: 'Generated site 66 (seed 2): open harbour, coast facing 148 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 28.9901079, lat_deg: 5.3072072}
land_file: gen-s2-066_land.geojson
domain: {lon_min_deg: 28.9803824, lat_min_deg: 5.2984236, lon_max_deg: 28.9998336, lat_max_deg: 5.3159906}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 207.3
    points:
    - [28.986225, 5.308908]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 600.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 28.9863184, lat_deg: 5.3099238, height_m: 9.8, yaw_deg: 171.0, pitch_deg: 7.4,
  fx_px: 650.8, fy_px: 650.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 28.983338, lat_deg: 5.3083101, height_m: 16.7, yaw_deg: 114.4, pitch_deg: 4.1,
  fx_px: 1959.1, fy_px: 1959.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 28.9910608, lat_deg: 5.3136104, height_m: 17.5, yaw_deg: 169.4, pitch_deg: 1.7,
  fx_px: 2446.7, fy_px: 2446.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 28.9864861, lat_deg: 5.3084921, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 28.9863597, lat_deg: 5.3097123, height_m: 7.4}
