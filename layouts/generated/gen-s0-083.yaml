# Generated site 83 (seed 0): basin harbour, coast facing 154 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-083
description: 'Generated site 83 (seed 0): basin harbour, coast facing 154 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -97.6222556, lat_deg: -0.5904259}
land_file: gen-s0-083_land.geojson
domain: {lon_min_deg: -97.6317993, lat_min_deg: -0.5987213, lon_max_deg: -97.6127119, lat_max_deg: -0.5821304}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 324.2
    points:
    - [-97.6240068, -0.5879223]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -97.6197864, lat_deg: -0.5841041, height_m: 12.3, yaw_deg: 128.3, pitch_deg: 6.0,
  fx_px: 565.2, fy_px: 565.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -97.6224024, lat_deg: -0.5852364, height_m: 19.6, yaw_deg: 158.3, pitch_deg: 5.6,
  fx_px: 1951.6, fy_px: 1951.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -97.6234564, lat_deg: -0.5857524, height_m: 29.6, yaw_deg: 126.3, pitch_deg: 6.9,
  fx_px: 1215.6, fy_px: 1215.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -97.6255902, lat_deg: -0.5872475, height_m: 11.0, yaw_deg: 165.3, pitch_deg: 6.7,
  fx_px: 1656.3, fy_px: 1656.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -97.6215437, lat_deg: -0.5887035, height_m: 5.1}
