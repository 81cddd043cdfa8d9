# Generated site 19 (seed 2): open harbour, coast facing 145 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-019
description: 'Generated site 19 (seed 2): open harbour, coast facing 145 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -32.6409832, lat_deg: 26.7360782}
land_file: gen-s2-019_land.geojson
domain: {lon_min_deg: -32.6532841, lat_min_deg: 26.7282676, lon_max_deg: -32.6286805, lat_max_deg: 26.7438877}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.4
    points:
    - [-32.6432231, 26.737324]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -32.649584, lat_deg: 26.7350475, height_m: 16.4, yaw_deg: 178.8, pitch_deg: 1.9,
  fx_px: 1213.2, fy_px: 1213.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -32.6374711, lat_deg: 26.7434795, height_m: 21.0, yaw_deg: 163.9, pitch_deg: 3.0,
  fx_px: 1158.8, fy_px: 1158.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -32.6390188, lat_deg: 26.7423046, height_m: 21.5, yaw_deg: 135.5, pitch_deg: 1.7,
  fx_px: 468.4, fy_px: 468.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -32.6425395, lat_deg: 26.7364497, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: -32.6456798, lat_deg: 26.7367366, height_m: 6.6}
