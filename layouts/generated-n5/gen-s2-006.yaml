# Generated site 6 (seed 2): basin harbour, coast facing 166 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-006
description: 'Generated site 6 (seed 2): basin harbour, coast facing 166 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -60.1217491, lat_deg: -12.0665352}
land_file: gen-s2-006_land.geojson
domain: {lon_min_deg: -60.1333831, lat_min_deg: -12.0744527, lon_max_deg: -60.1101159, lat_max_deg: -12.0586172}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 285.5
    points:
    - [-60.1247913, -12.0644484]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -60.1250918, lat_deg: -12.0629683, height_m: 28.3, yaw_deg: 181.9, pitch_deg: 4.8,
  fx_px: 688.9, fy_px: 688.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -60.1281314, lat_deg: -12.0638814, height_m: 29.2, yaw_deg: 164.7, pitch_deg: 1.6,
  fx_px: 580.5, fy_px: 580.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -60.1260207, lat_deg: -12.0632465, height_m: 16.2, yaw_deg: 149.3, pitch_deg: 5.3,
  fx_px: 473.5, fy_px: 473.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -60.1237448, lat_deg: -12.0660951, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -60.1229647, lat_deg: -12.0658618, height_m: 6.7}
