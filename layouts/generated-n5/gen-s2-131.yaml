# Generated site 131 (seed 2): open harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-131
description: 'Generated site 131 (seed 2): open harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 101.8168162, lat_deg: 21.7278886}
land_file: gen-s2-131_land.geojson
domain: {lon_min_deg: 101.8080912, lat_min_deg: 21.7208108, lon_max_deg: 101.8255421, lat_max_deg: 21.7349659}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 246.5
    points:
    - [101.8154947, 21.7254733]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 101.8167375, lat_deg: 21.7309943, height_m: 24.0, yaw_deg: 122.8, pitch_deg: 2.8,
  fx_px: 1564.8, fy_px: 1564.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 101.8149186, lat_deg: 21.7264671, height_m: 17.0, yaw_deg: 98.1, pitch_deg: 1.5,
  fx_px: 717.1, fy_px: 717.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 101.8178637, lat_deg: 21.7331093, height_m: 30.4, yaw_deg: 139.2, pitch_deg: 2.8,
  fx_px: 2409.9, fy_px: 2409.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 101.8163232, lat_deg: 21.7251349, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 101.8147833, lat_deg: 21.7263552, height_m: 4.4}
