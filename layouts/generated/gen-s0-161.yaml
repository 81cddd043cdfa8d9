# Generated site 161 (seed 0): open harbour, coast facing 183 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-161
description: 'Generated site 161 (seed 0): open harbour, coast facing 183 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 97.9371337, lat_deg: 45.4101646}
land_file: gen-s0-161_land.geojson
domain: {lon_min_deg: 97.9241398, lat_min_deg: 45.4034173, lon_max_deg: 97.9501307, lat_max_deg: 45.4169103}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 218.4
    points:
    - [97.9368667, 45.4119018]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 97.943435, lat_deg: 45.4124268, height_m: 22.2, yaw_deg: 178.4, pitch_deg: 4.1,
  fx_px: 594.6, fy_px: 594.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 97.9374083, lat_deg: 45.41272, height_m: 14.6, yaw_deg: 163.0, pitch_deg: 2.1,
  fx_px: 644.6, fy_px: 644.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 97.9424415, lat_deg: 45.4126208, height_m: 15.3, yaw_deg: 162.3, pitch_deg: 3.8,
  fx_px: 733.8, fy_px: 733.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 97.9409279, lat_deg: 45.4128846, height_m: 25.0, yaw_deg: 203.1, pitch_deg: 7.1,
  fx_px: 536.9, fy_px: 536.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 97.9376779, lat_deg: 45.4125824, height_m: 6.9}
