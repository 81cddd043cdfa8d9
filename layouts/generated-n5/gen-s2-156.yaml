# Generated site 156 (seed 2): open harbour, coast facing 162 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-156
description: 'Generated site 156 (seed 2): open harbour, coast facing 162 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -92.9227457, lat_deg: -31.9517889}
land_file: gen-s2-156_land.geojson
domain: {lon_min_deg: -92.9323436, lat_min_deg: -31.9586838, lon_max_deg: -92.9131493, lat_max_deg: -31.9448933}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.6
    points:
    - [-92.9261686, -31.952257]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -92.9241326, lat_deg: -31.9507435, height_m: 8.6, yaw_deg: 146.2, pitch_deg: 6.9,
  fx_px: 693.2, fy_px: 693.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -92.9191669, lat_deg: -31.9497724, height_m: 11.7, yaw_deg: 188.1, pitch_deg: 4.5,
  fx_px: 2463.0, fy_px: 2463.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -92.9176253, lat_deg: -31.9497049, height_m: 26.1, yaw_deg: 163.6, pitch_deg: 7.4,
  fx_px: 577.9, fy_px: 577.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -92.9266223, lat_deg: -31.9515302, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -92.9258786, lat_deg: -31.9529975, height_m: 6.7}
