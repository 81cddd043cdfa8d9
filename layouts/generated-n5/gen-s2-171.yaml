# Generated site 171 (seed 2): open harbour, coast facing 153 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-171
description: 'Generated site 171 (seed 2): open harbour, coast facing 153 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -58.4190659, lat_deg: -12.4056566}
land_file: gen-s2-171_land.geojson
domain: {lon_min_deg: -58.4306885, lat_min_deg: -12.4135133, lon_max_deg: -58.407444, lat_max_deg: -12.3977993}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 255.1
    points:
    - [-58.4179043, -12.4005304]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -58.4221823, lat_deg: -12.4017101, height_m: 15.2, yaw_deg: 178.0, pitch_deg: 2.9,
  fx_px: 591.7, fy_px: 591.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -58.4195993, lat_deg: -12.4011119, height_m: 14.8, yaw_deg: 126.0, pitch_deg: 3.7,
  fx_px: 1191.4, fy_px: 1191.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -58.4251895, lat_deg: -12.4031377, height_m: 31.9, yaw_deg: 174.6, pitch_deg: 6.4,
  fx_px: 558.8, fy_px: 558.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -58.417483, lat_deg: -12.4013549, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -58.4178862, lat_deg: -12.3993575, height_m: 4.7}
