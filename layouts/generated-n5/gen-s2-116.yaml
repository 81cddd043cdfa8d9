# Generated site 116 (seed 2): open harbour, coast facing 161 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-116
description: 'Generated site 116 (seed 2): open harbour, coast facing 161 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 156.7476892, lat_deg: 6.9369648}
land_file: gen-s2-116_land.geojson
domain: {lon_min_deg: 156.7383431, lat_min_deg: 6.9280433, lon_max_deg: 156.7570357, lat_max_deg: 6.9458862}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 246.2
    points:
    - [156.7492175, 6.9405336]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 156.7441856, lat_deg: 6.9397564, height_m: 15.4, yaw_deg: 138.7, pitch_deg: 4.2,
  fx_px: 1236.1, fy_px: 1236.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 156.7443023, lat_deg: 6.9397126, height_m: 20.0, yaw_deg: 136.4, pitch_deg: 5.7,
  fx_px: 489.2, fy_px: 489.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 156.7420951, lat_deg: 6.93929, height_m: 33.7, yaw_deg: 141.9, pitch_deg: 6.6,
  fx_px: 1483.2, fy_px: 1483.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 156.7494191, lat_deg: 6.9416184, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: 156.7494913, lat_deg: 6.9397361, height_m: 4.9}
