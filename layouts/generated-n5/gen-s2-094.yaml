# Generated site 94 (seed 2): basin harbour, coast facing 192 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-094
description: 'Generated site 94 (seed 2): basin harbour, coast facing 192 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -46.9732474, lat_deg: -47.5825628}
land_file: gen-s2-094_land.geojson
domain: {lon_min_deg: -46.990515, lat_min_deg: -47.5890294, lon_max_deg: -46.955984, lat_max_deg: -47.5760936}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 282.3
    points:
    - [-46.9694097, -47.5816803]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -46.9709813, lat_deg: -47.5802927, height_m: 27.9, yaw_deg: 214.1, pitch_deg: 4.9,
  fx_px: 1763.1, fy_px: 1763.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -46.9663343, lat_deg: -47.5812022, height_m: 32.3, yaw_deg: 194.1, pitch_deg: 2.7,
  fx_px: 1524.9, fy_px: 1524.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -46.973784, lat_deg: -47.580373, height_m: 32.7, yaw_deg: 212.7, pitch_deg: 6.5,
  fx_px: 1492.2, fy_px: 1492.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -46.9673996, lat_deg: -47.5833968, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -46.9684915, lat_deg: -47.5832758, height_m: 4.2}
