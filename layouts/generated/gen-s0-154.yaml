# Generated site 154 (seed 0): basin harbour, coast facing 285 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-154
description: 'Generated site 154 (seed 0): basin harbour, coast facing 285 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 112.353474, lat_deg: -22.3035342}
land_file: gen-s0-154_land.geojson
domain: {lon_min_deg: 112.3417904, lat_min_deg: -22.3127699, lon_max_deg: 112.3651561, lat_max_deg: -22.2942976}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 269.4
    points:
    - [112.3535847, -22.3081005]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 112.3571491, lat_deg: -22.3015124, height_m: 26.8, yaw_deg: 306.5, pitch_deg: 1.4,
  fx_px: 1618.2, fy_px: 1618.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 112.3575213, lat_deg: -22.2994117, height_m: 26.8, yaw_deg: 301.6, pitch_deg: 3.2,
  fx_px: 488.2, fy_px: 488.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 112.3551365, lat_deg: -22.3077131, height_m: 31.9, yaw_deg: 303.8, pitch_deg: 1.3,
  fx_px: 2206.4, fy_px: 2206.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 112.3515452, lat_deg: -22.3079317, height_m: 6.9}
