# Generated site 0 (seed 2): open harbour, coast facing 262 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-000
description: 'Generated site 0 (seed 2): open harbour, coast facing 262 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -72.5431884, lat_deg: 37.7070889}
land_file: gen-s2-000_land.geojson
domain: {lon_min_deg: -72.5538104, lat_min_deg: 37.6986189, lon_max_deg: -72.5325639, lat_max_deg: 37.7155579}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 251.2
    points:
    - [-72.539522, 37.7035024]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -72.53868, lat_deg: 37.7074316, height_m: 33.0, yaw_deg: 281.6, pitch_deg: 4.3,
  fx_px: 1589.2, fy_px: 1589.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -72.5386346, lat_deg: 37.7050811, height_m: 31.9, yaw_deg: 234.6, pitch_deg: 5.8,
  fx_px: 1878.7, fy_px: 1878.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -72.5381318, lat_deg: 37.7031307, height_m: 24.0, yaw_deg: 255.7, pitch_deg: 7.0,
  fx_px: 1225.2, fy_px: 1225.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -72.5381808, lat_deg: 37.7031012, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -72.5406259, lat_deg: 37.7033835, height_m: 7.6}
