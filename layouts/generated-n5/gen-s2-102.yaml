# Generated site 102 (seed 2): basin harbour, coast facing 98 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-102
description: 'Generated site 102 (seed 2): basin harbour, coast facing 98 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -58.6285342, lat_deg: -12.2435549}
land_file: gen-s2-102_land.geojson
domain: {lon_min_deg: -58.6392045, lat_min_deg: -12.2529658, lon_max_deg: -58.6178648, lat_max_deg: -12.2341436}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 268.3
    points:
    - [-58.6295432, -12.2415546]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -58.631387, lat_deg: -12.2445703, height_m: 11.1, yaw_deg: 109.6, pitch_deg: 7.4,
  fx_px: 495.5, fy_px: 495.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -58.6319827, lat_deg: -12.2469503, height_m: 20.3, yaw_deg: 128.9, pitch_deg: 2.1,
  fx_px: 2053.8, fy_px: 2053.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -58.6304107, lat_deg: -12.2382191, height_m: 16.0, yaw_deg: 88.3, pitch_deg: 5.1,
  fx_px: 1167.3, fy_px: 1167.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -58.6280076, lat_deg: -12.2408301, height_m: 8.0}
- {type: lidar, name: lidar_2, lon_deg: -58.6279523, lat_deg: -12.2401848, height_m: 5.6}
