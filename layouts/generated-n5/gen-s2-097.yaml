# Generated site 97 (seed 2): open harbour, coast facing 298 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-097
description: 'Generated site 97 (seed 2): open harbour, coast facing 298 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -86.6442402, lat_deg: -35.338244}
land_file: gen-s2-097_land.geojson
domain: {lon_min_deg: -86.6551427, lat_min_deg: -35.346359, lon_max_deg: -86.6333399, lat_max_deg: -35.3301281}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 264.0
    points:
    - [-86.6429055, -35.3395758]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -86.6410033, lat_deg: -35.3384448, height_m: 19.0, yaw_deg: 264.5, pitch_deg: 2.3,
  fx_px: 1543.5, fy_px: 1543.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -86.6411441, lat_deg: -35.3388322, height_m: 13.2, yaw_deg: 326.1, pitch_deg: 2.4,
  fx_px: 1639.7, fy_px: 1639.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -86.6439665, lat_deg: -35.3435148, height_m: 33.4, yaw_deg: 292.8, pitch_deg: 3.8,
  fx_px: 729.8, fy_px: 729.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -86.6420079, lat_deg: -35.3405762, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -86.643985, lat_deg: -35.3391084, height_m: 4.8}
