# Generated site 166 (seed 2): open harbour, coast facing 113 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-166
description: 'Generated site 166 (seed 2): open harbour, coast facing 113 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 140.9649923, lat_deg: 37.767422}
land_file: gen-s2-166_land.geojson
domain: {lon_min_deg: 140.9512566, lat_min_deg: 37.7599209, lon_max_deg: 140.9787309, lat_max_deg: 37.7749215}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 240.3
    points:
    - [140.9656286, 37.7702216]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 140.9593131, lat_deg: 37.7632842, height_m: 34.0, yaw_deg: 105.2, pitch_deg: 6.9,
  fx_px: 485.4, fy_px: 485.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 140.962405, lat_deg: 37.7670793, height_m: 35.0, yaw_deg: 135.0, pitch_deg: 3.6,
  fx_px: 2229.6, fy_px: 2229.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 140.964606, lat_deg: 37.7709056, height_m: 32.6, yaw_deg: 129.4, pitch_deg: 7.4,
  fx_px: 1263.6, fy_px: 1263.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 140.9665419, lat_deg: 37.7699163, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 140.9648435, lat_deg: 37.7710705, height_m: 4.4}
