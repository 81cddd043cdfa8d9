# Generated site 27 (seed 2): open harbour, coast facing 331 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-027
description: 'Generated site 27 (seed 2): open harbour, coast facing 331 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 16.4834966, lat_deg: 43.9530859}
land_file: gen-s2-027_land.geojson
domain: {lon_min_deg: 16.4678647, lat_min_deg: 43.9464707, lon_max_deg: 16.4991321, lat_max_deg: 43.959699}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 210.8
    points:
    - [16.4835539, 43.9516819]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 16.4841067, lat_deg: 43.9511688, height_m: 17.5, yaw_deg: 0.2, pitch_deg: 7.1,
  fx_px: 482.1, fy_px: 482.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 16.490786, lat_deg: 43.9538328, height_m: 24.6, yaw_deg: 330.9, pitch_deg: 2.2,
  fx_px: 1309.3, fy_px: 1309.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 16.4782903, lat_deg: 43.9484625, height_m: 23.4, yaw_deg: 351.5, pitch_deg: 1.8,
  fx_px: 612.4, fy_px: 612.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 16.4874331, lat_deg: 43.9526597, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 16.4832004, lat_deg: 43.9521354, height_m: 5.7}
