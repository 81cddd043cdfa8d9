# Generated site 22 (seed 0): open harbour, coast facing 37 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-022
description: 'Generated site 22 (seed 0): open harbour, coast facing 37 deg, 4 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -144.3079376, lat_deg: -24.8139294}
land_file: gen-s0-022_land.geojson
domain: {lon_min_deg: -144.318987, lat_min_deg: -24.8208298, lon_max_deg: -144.2968893, lat_max_deg: -24.8070281}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.6
    points:
    - [-144.3088626, -24.8156867]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -144.3066654, lat_deg: -24.8179788, height_m: 15.5, yaw_deg: 39.2, pitch_deg: 6.6,
  fx_px: 640.4, fy_px: 640.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -144.3124609, lat_deg: -24.8141861, height_m: 10.2, yaw_deg: 56.0, pitch_deg: 1.1,
  fx_px: 1261.5, fy_px: 1261.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -144.3043839, lat_deg: -24.819353, height_m: 12.6, yaw_deg: 7.5, pitch_deg: 5.6,
  fx_px: 569.5, fy_px: 569.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -144.3099849, lat_deg: -24.8158427, height_m: 9.4, yaw_deg: 62.9, pitch_deg: 5.3,
  fx_px: 483.8, fy_px: 483.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -144.3084586, lat_deg: -24.8152005, height_m: 4.8}
