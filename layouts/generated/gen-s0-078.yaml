# Generated site 78 (seed 0): basin harbour, coast facing 93 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-078
description: 'Generated site 78 (seed 0): basin harbour, coast facing 93 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 149.1727076, lat_deg: 54.7175215}
land_file: gen-s0-078_land.geojson
domain: {lon_min_deg: 149.1575752, lat_min_deg: 54.7099012, lon_max_deg: 149.1878458, lat_max_deg: 54.7251398}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 294.9
    points:
    - [149.1688865, 54.7167048]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 149.1655409, lat_deg: 54.713245, height_m: 23.9, yaw_deg: 71.9, pitch_deg: 6.4,
  fx_px: 1284.7, fy_px: 1284.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 149.1654428, lat_deg: 54.7153209, height_m: 31.2, yaw_deg: 62.6, pitch_deg: 4.6,
  fx_px: 2411.7, fy_px: 2411.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 149.1662713, lat_deg: 54.7191042, height_m: 14.4, yaw_deg: 93.5, pitch_deg: 5.3,
  fx_px: 2599.6, fy_px: 2599.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 149.1722056, lat_deg: 54.7180654, height_m: 6.0}
