# Generated site 10 (seed 2): open harbour, coast facing 309 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-010
description: 'Generated site 10 (seed 2): open harbour, coast facing 309 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -170.4522898, lat_deg: -11.1201776}
land_file: gen-s2-010_land.geojson
domain: {lon_min_deg: -170.4638338, lat_min_deg: -11.127461, lon_max_deg: -170.4407464, lat_max_deg: -11.1128938}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 214.1
    points:
    - [-170.448883, -11.1184033]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -170.4509685, lat_deg: -11.1224656, height_m: 24.4, yaw_deg: 325.6, pitch_deg: 5.1,
  fx_px: 1789.7, fy_px: 1789.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -170.4464391, lat_deg: -11.1169209, height_m: 11.2, yaw_deg: 304.2, pitch_deg: 6.9,
  fx_px: 1229.1, fy_px: 1229.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -170.4511652, lat_deg: -11.12247, height_m: 16.6, yaw_deg: 330.4, pitch_deg: 3.0,
  fx_px: 720.2, fy_px: 720.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -170.4487023, lat_deg: -11.1192466, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: -170.4493173, lat_deg: -11.1180553, height_m: 5.9}
