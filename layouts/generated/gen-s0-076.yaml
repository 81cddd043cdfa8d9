# Generated site 76 (seed 0): open harbour, coast facing 79 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-076
description: 'Generated site 76 (seed 0): open harbour, coast facing 79 deg, 3 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -147.0028975, lat_deg: 29.1763759}
land_file: gen-s0-076_land.geojson
domain: {lon_min_deg: -147.0131227, lat_min_deg: 29.168378, lon_max_deg: -146.9926708, lat_max_deg: 29.1843731}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 260.2
    points:
    - [-147.0055349, 29.1781374]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -147.0054015, lat_deg: 29.1713683, height_m: 19.9, yaw_deg: 86.0, pitch_deg: 5.9,
  fx_px: 1707.6, fy_px: 1707.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -147.0054901, lat_deg: 29.1715357, height_m: 22.5, yaw_deg: 54.1, pitch_deg: 6.8,
  fx_px: 616.6, fy_px: 616.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -147.0078134, lat_deg: 29.1808428, height_m: 11.1, yaw_deg: 95.7, pitch_deg: 5.1,
  fx_px: 661.5, fy_px: 661.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -147.0068646, lat_deg: 29.178466, height_m: 6.4}
