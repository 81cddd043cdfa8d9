# Generated site 39 (seed 2): open harbour, coast facing 304 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-039
description: 'Generated site 39 (seed 2): open harbour, coast facing 304 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -92.7045305, lat_deg: -17.405179}
land_file: gen-s2-039_land.geojson
domain: {lon_min_deg: -92.7138797, lat_min_deg: -17.4132778, lon_max_deg: -92.6951822, lat_max_deg: -17.3970798}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 254.7
    points:
    - [-92.702405, -17.4044789]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -92.7072742, lat_deg: -17.4115262, height_m: 17.2, yaw_deg: 337.5, pitch_deg: 3.2,
  fx_px: 1546.5, fy_px: 1546.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -92.701583, lat_deg: -17.4053558, height_m: 23.4, yaw_deg: 320.1, pitch_deg: 4.2,
  fx_px: 579.7, fy_px: 579.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -92.700452, lat_deg: -17.40352, height_m: 33.5, yaw_deg: 313.0, pitch_deg: 4.1,
  fx_px: 643.3, fy_px: 643.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -92.7018225, lat_deg: -17.4055066, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: -92.7032003, lat_deg: -17.403967, height_m: 7.0}
