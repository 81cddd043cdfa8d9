# Generated site 123 (seed 2): open harbour, coast facing 70 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-123
description: 'Generated site 123 (seed 2): open harbour, coast facing 70 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -124.0736477, lat_deg: -49.9971514}
land_file: gen-s2-123_land.geojson
domain: {lon_min_deg: -124.0872734, lat_min_deg: -50.0052252, lon_max_deg: -124.0600266, lat_max_deg: -49.989076}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.5
    points:
    - [-124.0778472, -49.9987007]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -124.0800015, lat_deg: -49.9965454, height_m: 12.1, yaw_deg: 82.5, pitch_deg: 5.9,
  fx_px: 652.7, fy_px: 652.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -124.0766056, lat_deg: -50.0025235, height_m: 17.5, yaw_deg: 63.0, pitch_deg: 5.5,
  fx_px: 1779.5, fy_px: 1779.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -124.0773992, lat_deg: -50.0013851, height_m: 20.8, yaw_deg: 91.9, pitch_deg: 5.0,
  fx_px: 679.4, fy_px: 679.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -124.0767104, lat_deg: -49.9984405, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: -124.0794348, lat_deg: -49.9984915, height_m: 7.7}
