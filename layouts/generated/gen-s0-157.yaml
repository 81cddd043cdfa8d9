# Generated site 157 (seed 0): open harbour, coast facing 100 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-157
description: 'Generated site 157 (seed 0): open harbour, coast facing 100 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -152.665571, lat_deg: 4.9507793}
land_file: gen-s0-157_land.geojson
domain: {lon_min_deg: -152.6746241, lat_min_deg: 4.9412184, lon_max_deg: -152.6565175, lat_max_deg: 4.9603401}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.3
    points:
    - [-152.667854, 4.9502868]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -152.6675046, lat_deg: 4.9573219, height_m: 31.0, yaw_deg: 69.3, pitch_deg: 3.9,
  fx_px: 2180.1, fy_px: 2180.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -152.6691049, lat_deg: 4.9469826, height_m: 15.2, yaw_deg: 103.8, pitch_deg: 5.4,
  fx_px: 2429.9, fy_px: 2429.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -152.6674845, lat_deg: 4.9576267, height_m: 26.9, yaw_deg: 115.7, pitch_deg: 3.1,
  fx_px: 2062.9, fy_px: 2062.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -152.6673009, lat_deg: 4.950187, height_m: 5.6}
