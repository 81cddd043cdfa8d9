# Generated site 58 (seed 2): open harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-058
description: 'Generated site 58 (seed 2): open harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 47.6021923, lat_deg: 50.2447402}
land_file: gen-s2-058_land.geojson
domain: {lon_min_deg: 47.5876011, lat_min_deg: 50.2381211, lon_max_deg: 47.6167876, lat_max_deg: 50.2513574}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 238.2
    points:
    - [47.6035089, 50.2475176]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 47.6004054, lat_deg: 50.2470902, height_m: 9.2, yaw_deg: 173.0, pitch_deg: 7.3,
  fx_px: 2536.0, fy_px: 2536.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 47.6007563, lat_deg: 50.2474716, height_m: 13.8, yaw_deg: 154.9, pitch_deg: 2.2,
  fx_px: 504.4, fy_px: 504.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 47.5954383, lat_deg: 50.243777, height_m: 19.3, yaw_deg: 118.7, pitch_deg: 5.7,
  fx_px: 696.9, fy_px: 696.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 47.6032303, lat_deg: 50.2485364, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 47.6042983, lat_deg: 50.2469429, height_m: 7.7}
