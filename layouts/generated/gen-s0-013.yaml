# Generated site 13 (seed 0): open harbour, coast facing 144 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-013
description: 'Generated site 13 (seed 0): open harbour, coast facing 144 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -139.4317698, lat_deg: -8.9225995}
land_file: gen-s0-013_land.geojson
domain: {lon_min_deg: -139.4414113, lat_min_deg: -8.931045, lon_max_deg: -139.4221288, lat_max_deg: -8.9141537}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 243.8
    points:
    - [-139.4298807, -8.9192302]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -139.4291699, lat_deg: -8.9177389, height_m: 28.9, yaw_deg: 167.8, pitch_deg: 1.6,
  fx_px: 717.4, fy_px: 717.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -139.433699, lat_deg: -8.9211851, height_m: 28.7, yaw_deg: 116.6, pitch_deg: 2.5,
  fx_px: 653.6, fy_px: 653.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -139.4308471, lat_deg: -8.9186673, height_m: 21.4, yaw_deg: 147.3, pitch_deg: 6.3,
  fx_px: 740.6, fy_px: 740.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -139.4286743, lat_deg: -8.9176352, height_m: 28.9, yaw_deg: 165.5, pitch_deg: 5.5,
  fx_px: 1461.8, fy_px: 1461.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -139.4300215, lat_deg: -8.918208, height_m: 8.2, yaw_deg: 124.4, pitch_deg: 4.7,
  fx_px: 756.9, fy_px: 756.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -139.4293987, lat_deg: -8.9198971, height_m: 4.2}
