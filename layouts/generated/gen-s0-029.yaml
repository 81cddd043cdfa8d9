# Generated site 29 (seed 0): open harbour, coast facing 123 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-029
description: 'Generated site 29 (seed 0): open harbour, coast facing 123 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -6.707507, lat_deg: -38.3152427}
land_file: gen-s0-029_land.geojson
domain: {lon_min_deg: -6.7213598, lat_min_deg: -38.3229835, lon_max_deg: -6.6936571, lat_max_deg: -38.3075002}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 270.2
    points:
    - [-6.7108002, -38.312479]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -6.7170019, lat_deg: -38.3177367, height_m: 31.1, yaw_deg: 154.6, pitch_deg: 1.6,
  fx_px: 1966.4, fy_px: 1966.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -6.7162029, lat_deg: -38.3156004, height_m: 12.4, yaw_deg: 153.1, pitch_deg: 7.8,
  fx_px: 1687.1, fy_px: 1687.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -6.7116716, lat_deg: -38.3113852, height_m: 4.6}
