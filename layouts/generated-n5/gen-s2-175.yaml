# Generated site 175 (seed 2): basin harbour, coast facing 131 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-175
description: 'Generated site 175 (seed 2): basin harbour, coast facing 131 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 91.706209, lat_deg: -38.0994266}
land_file: gen-s2-175_land.geojson
domain: {lon_min_deg: 91.6948004, lat_min_deg: -38.1079274, lon_max_deg: 91.717615, lat_max_deg: -38.0909247}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 310.6
    points:
    - [91.7052946, -38.0998408]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 91.7000587, lat_deg: -38.1010922, height_m: 33.8, yaw_deg: 121.7, pitch_deg: 6.1,
  fx_px: 536.3, fy_px: 536.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 91.6997702, lat_deg: -38.1013205, height_m: 25.9, yaw_deg: 148.7, pitch_deg: 4.3,
  fx_px: 2562.0, fy_px: 2562.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 91.7081647, lat_deg: -38.0941202, height_m: 9.2, yaw_deg: 144.8, pitch_deg: 2.0,
  fx_px: 1726.7, fy_px: 1726.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 91.7084421, lat_deg: -38.0998045, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: 91.7081039, lat_deg: -38.1001617, height_m: 6.3}
