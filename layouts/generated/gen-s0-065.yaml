# Generated site 65 (seed 0): open harbour, coast facing 112 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-065
description: 'Generated site 65 (seed 0): open harbour, coast facing 112 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -154.8666992, lat_deg: 20.0075856}
land_file: gen-s0-065_land.geojson
domain: {lon_min_deg: -154.8773075, lat_min_deg: 19.9980814, lon_max_deg: -154.8560895, lat_max_deg: 20.0170891}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.3
    points:
    - [-154.8683143, 20.0101536]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -154.8677458, lat_deg: 20.0146596, height_m: 13.8, yaw_deg: 139.8, pitch_deg: 5.7,
  fx_px: 1747.7, fy_px: 1747.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -154.8707493, lat_deg: 20.0086818, height_m: 19.6, yaw_deg: 140.4, pitch_deg: 5.5,
  fx_px: 2160.6, fy_px: 2160.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -154.8726965, lat_deg: 20.0022362, height_m: 30.5, yaw_deg: 113.7, pitch_deg: 6.0,
  fx_px: 736.1, fy_px: 736.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -154.8692569, lat_deg: 20.0111059, height_m: 4.9}
