# Generated site 125 (seed 0): open harbour, coast facing 63 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-125
description: 'Generated site 125 (seed 0): open harbour, coast facing 63 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -108.8557548, lat_deg: 31.2611276}
land_file: gen-s0-125_land.geojson
domain: {lon_min_deg: -108.8654127, lat_min_deg: 31.2542118, lon_max_deg: -108.8460955, lat_max_deg: 31.2680426}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 219.6
    points:
    - [-108.8555081, 31.2586617]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -108.8577689, lat_deg: 31.2632271, height_m: 10.3, yaw_deg: 47.9, pitch_deg: 4.7,
  fx_px: 1499.6, fy_px: 1499.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -108.8573568, lat_deg: 31.2612743, height_m: 34.3, yaw_deg: 40.9, pitch_deg: 3.2,
  fx_px: 530.9, fy_px: 530.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -108.8576483, lat_deg: 31.2624896, height_m: 11.7, yaw_deg: 79.5, pitch_deg: 5.8,
  fx_px: 1966.5, fy_px: 1966.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -108.8570445, lat_deg: 31.2605392, height_m: 10.8, yaw_deg: 32.8, pitch_deg: 5.3,
  fx_px: 502.5, fy_px: 502.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -108.858888, lat_deg: 31.2647959, height_m: 27.8, yaw_deg: 84.5, pitch_deg: 4.4,
  fx_px: 1247.4, fy_px: 1247.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -108.8563459, lat_deg: 31.2581825, height_m: 25.0, yaw_deg: 49.4, pitch_deg: 5.7,
  fx_px: 1921.3, fy_px: 1921.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -108.8565398, lat_deg: 31.258811, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: -108.8548881, lat_deg: 31.2589385, height_m: 5.1}
