# Generated site 93 (seed 2): basin harbour, coast facing 198 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-093
description: 'Generated site 93 (seed 2): basin harbour, coast facing 198 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 167.642384, lat_deg: 16.8768076}
land_file: gen-s2-093_land.geojson
domain: {lon_min_deg: 167.6311118, lat_min_deg: 16.8676017, lon_max_deg: 167.6536572, lat_max_deg: 16.8860128}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 308.9
    points:
    - [167.6441579, 16.877778]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 167.6423684, lat_deg: 16.879958, height_m: 27.8, yaw_deg: 182.3, pitch_deg: 7.7,
  fx_px: 1391.4, fy_px: 1391.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 167.6367722, lat_deg: 16.8818679, height_m: 17.5, yaw_deg: 207.6, pitch_deg: 3.4,
  fx_px: 1180.1, fy_px: 1180.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 167.637606, lat_deg: 16.8815342, height_m: 17.4, yaw_deg: 180.5, pitch_deg: 5.9,
  fx_px: 1585.1, fy_px: 1585.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 167.6454065, lat_deg: 16.8756348, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: 167.6445956, lat_deg: 16.8758482, height_m: 4.4}
