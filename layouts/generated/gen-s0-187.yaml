# Generated site 187 (seed 0): open harbour, coast facing 256 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-187
description: 'Generated site 187 (seed 0): open harbour, coast facing 256 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -48.6794145, lat_deg: -43.7423801}
land_file: gen-s0-187_land.geojson
domain: {lon_min_deg: -48.6950104, lat_min_deg: -43.7499976, lon_max_deg: -48.6638225, lat_max_deg: -43.7347605}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.1
    points:
    - [-48.6785858, -43.7404731]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -48.6762575, lat_deg: -43.7443077, height_m: 17.0, yaw_deg: 270.7, pitch_deg: 1.6,
  fx_px: 710.6, fy_px: 710.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -48.6763432, lat_deg: -43.7429241, height_m: 16.8, yaw_deg: 283.1, pitch_deg: 3.5,
  fx_px: 607.0, fy_px: 607.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -48.6767977, lat_deg: -43.7422659, height_m: 21.7, yaw_deg: 279.3, pitch_deg: 7.8,
  fx_px: 2483.7, fy_px: 2483.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -48.6753918, lat_deg: -43.7458966, height_m: 15.0, yaw_deg: 274.7, pitch_deg: 5.7,
  fx_px: 1938.9, fy_px: 1938.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -48.6772099, lat_deg: -43.7407753, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: -48.6796207, lat_deg: -43.7406651, height_m: 5.3}
