# Generated site 74 (seed 2): open harbour, coast facing 44 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-074
description: 'Generated site 74 (seed 2): open harbour, coast facing 44 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -69.4096382, lat_deg: 48.961088}
land_file: gen-s2-074_land.geojson
domain: {lon_min_deg: -69.4225498, lat_min_deg: 48.9524485, lon_max_deg: -69.3967221, lat_max_deg: 48.9697261}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 273.3
    points:
    - [-69.41177, 48.9575341]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -69.4098834, lat_deg: 48.9537617, height_m: 27.4, yaw_deg: 60.3, pitch_deg: 3.0,
  fx_px: 2522.9, fy_px: 2522.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -69.4199794, lat_deg: 48.960925, height_m: 25.8, yaw_deg: 40.0, pitch_deg: 1.5,
  fx_px: 629.8, fy_px: 629.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -69.407991, lat_deg: 48.952954, height_m: 9.5, yaw_deg: 17.2, pitch_deg: 4.2,
  fx_px: 712.4, fy_px: 712.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -69.4106327, lat_deg: 48.9583148, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: -69.4136213, lat_deg: 48.9570424, height_m: 7.7}
