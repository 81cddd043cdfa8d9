# Generated site 82 (seed 2): open harbour, coast facing 300 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-082
description: 'Generated site 82 (seed 2): open harbour, coast facing 300 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -21.4242068, lat_deg: -24.5685265}
land_file: gen-s2-082_land.geojson
domain: {lon_min_deg: -21.4356244, lat_min_deg: -24.5749028, lon_max_deg: -21.4127904, lat_max_deg: -24.5621492}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.3
    points:
    - [-21.4221856, -24.5682122]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -21.4221681, lat_deg: -24.5698051, height_m: 34.9, yaw_deg: 269.6, pitch_deg: 5.4,
  fx_px: 474.2, fy_px: 474.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -21.4207234, lat_deg: -24.5664594, height_m: 29.8, yaw_deg: 290.3, pitch_deg: 3.2,
  fx_px: 1353.4, fy_px: 1353.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -21.4229982, lat_deg: -24.5709682, height_m: 12.0, yaw_deg: 294.9, pitch_deg: 5.6,
  fx_px: 1804.0, fy_px: 1804.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -21.4227589, lat_deg: -24.5679048, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -21.4230125, lat_deg: -24.5708585, height_m: 5.1}
