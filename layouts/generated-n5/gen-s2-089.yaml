# Generated site 89 (seed 2): basin harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-089
description: 'Generated site 89 (seed 2): basin harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -125.5438848, lat_deg: -39.874937}
land_file: gen-s2-089_land.geojson
domain: {lon_min_deg: -125.5559351, lat_min_deg: -39.8812846, lon_max_deg: -125.5318367, lat_max_deg: -39.8685881}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 255.4
    points:
    - [-125.5439878, -39.8758771]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -125.5485805, lat_deg: -39.8768343, height_m: 10.4, yaw_deg: 16.5, pitch_deg: 7.2,
  fx_px: 2269.1, fy_px: 2269.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -125.5493353, lat_deg: -39.8768762, height_m: 14.6, yaw_deg: 334.1, pitch_deg: 2.0,
  fx_px: 633.9, fy_px: 633.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -125.5448686, lat_deg: -39.8771285, height_m: 29.2, yaw_deg: 27.5, pitch_deg: 6.4,
  fx_px: 1733.9, fy_px: 1733.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -125.5460758, lat_deg: -39.8747792, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -125.5450963, lat_deg: -39.8746758, height_m: 6.8}
