# Generated site 119 (seed 2): open harbour, coast facing 259 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-119
description: 'Generated site 119 (seed 2): open harbour, coast facing 259 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 99.3203731, lat_deg: -49.8876444}
land_file: gen-s2-119_land.geojson
domain: {lon_min_deg: 99.3041803, lat_min_deg: -49.8961076, lon_max_deg: 99.3365602, lat_max_deg: -49.8791789}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 269.5
    points:
    - [99.3245664, -49.8864919]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 99.3279347, lat_deg: -49.8914195, height_m: 14.8, yaw_deg: 274.4, pitch_deg: 4.9,
  fx_px: 1382.9, fy_px: 1382.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 99.3252303, lat_deg: -49.8819327, height_m: 21.4, yaw_deg: 274.9, pitch_deg: 7.5,
  fx_px: 594.4, fy_px: 594.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 99.326019, lat_deg: -49.88378, height_m: 15.8, yaw_deg: 281.3, pitch_deg: 2.7,
  fx_px: 598.3, fy_px: 598.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 99.322972, lat_deg: -49.8866831, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: 99.3264911, lat_deg: -49.8868097, height_m: 5.7}
