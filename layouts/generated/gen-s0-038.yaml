# Generated site 38 (seed 0): open harbour, coast facing 135 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-038
description: 'Generated site 38 (seed 0): open harbour, coast facing 135 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -11.7300221, lat_deg: 32.585953}
land_file: gen-s0-038_land.geojson
domain: {lon_min_deg: -11.7430322, lat_min_deg: 32.578346, lon_max_deg: -11.7170098, lat_max_deg: 32.5935587}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 227.3
    points:
    - [-11.7280299, 32.5883555]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -11.7269688, lat_deg: 32.5906258, height_m: 12.2, yaw_deg: 131.1, pitch_deg: 1.5,
  fx_px: 1150.2, fy_px: 1150.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -11.73714, lat_deg: 32.5829752, height_m: 13.3, yaw_deg: 122.9, pitch_deg: 1.1,
  fx_px: 711.8, fy_px: 711.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -11.7378691, lat_deg: 32.5822364, height_m: 17.1, yaw_deg: 109.4, pitch_deg: 6.5,
  fx_px: 2626.2, fy_px: 2626.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -11.7382339, lat_deg: 32.5820134, height_m: 29.1, yaw_deg: 142.1, pitch_deg: 3.5,
  fx_px: 535.8, fy_px: 535.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -11.7274677, lat_deg: 32.5878837, height_m: 5.6}
