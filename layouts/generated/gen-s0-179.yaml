# Generated site 179 (seed 0): basin harbour, coast facing 313 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-179
description: 'Generated site 179 (seed 0): basin harbour, coast facing 313 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 107.8341723, lat_deg: -4.1743792}
land_file: gen-s0-179_land.geojson
domain: {lon_min_deg: 107.8241046, lat_min_deg: -4.1817386, lon_max_deg: 107.8442399, lat_max_deg: -4.1670197}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 249.6
    points:
    - [107.8372067, -4.1757993]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 107.8392556, lat_deg: -4.1757405, height_m: 12.7, yaw_deg: 312.5, pitch_deg: 4.8,
  fx_px: 631.1, fy_px: 631.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 107.841343, lat_deg: -4.1732028, height_m: 25.2, yaw_deg: 309.1, pitch_deg: 5.2,
  fx_px: 547.6, fy_px: 547.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 107.8371487, lat_deg: -4.1771724, height_m: 21.2, yaw_deg: 281.0, pitch_deg: 6.6,
  fx_px: 645.2, fy_px: 645.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 107.8332492, lat_deg: -4.1808946, height_m: 8.0, yaw_deg: 319.2, pitch_deg: 2.7,
  fx_px: 2066.0, fy_px: 2066.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 107.8353164, lat_deg: -4.1760094, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: 107.835563, lat_deg: -4.1756888, height_m: 4.7}
