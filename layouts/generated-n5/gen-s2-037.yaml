# Generated site 37 (seed 2): open harbour, coast facing 336 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-037
description: 'Generated site 37 (seed 2): open harbour, coast facing 336 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 90.567767, lat_deg: 4.5307517}
land_file: gen-s2-037_land.geojson
domain: {lon_min_deg: 90.5565163, lat_min_deg: 4.5212913, lon_max_deg: 90.579018, lat_max_deg: 4.5402119}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 262.5
    points:
    - [90.5660262, 4.5257115]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 90.565353, lat_deg: 4.523923, height_m: 20.4, yaw_deg: 315.0, pitch_deg: 1.9,
  fx_px: 535.5, fy_px: 535.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 90.5629998, lat_deg: 4.5232322, height_m: 27.7, yaw_deg: 344.6, pitch_deg: 2.0,
  fx_px: 642.1, fy_px: 642.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 90.57467, lat_deg: 4.5284662, height_m: 25.4, yaw_deg: 343.7, pitch_deg: 1.6,
  fx_px: 564.2, fy_px: 564.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 90.5656208, lat_deg: 4.5266144, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: 90.5659868, lat_deg: 4.5244785, height_m: 6.5}
