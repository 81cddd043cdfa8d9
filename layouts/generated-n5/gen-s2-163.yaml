# Generated site 163 (seed 2): basin harbour, coast facing 360 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-163
description: 'Generated site 163 (seed 2): basin harbour, coast facing 360 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 68.2555204, lat_deg: 8.3223382}
land_file: gen-s2-163_land.geojson
domain: {lon_min_deg: 68.244376, lat_min_deg: 8.3134014, lon_max_deg: 68.2666653, lat_max_deg: 8.3312746}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 294.4
    points:
    - [68.25667, 8.3211615]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 68.2553485, lat_deg: 8.3194916, height_m: 24.4, yaw_deg: 347.9, pitch_deg: 1.6,
  fx_px: 578.4, fy_px: 578.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 68.2493029, lat_deg: 8.3191419, height_m: 34.1, yaw_deg: 350.0, pitch_deg: 3.4,
  fx_px: 468.1, fy_px: 468.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 68.2547356, lat_deg: 8.3195642, height_m: 32.2, yaw_deg: 23.6, pitch_deg: 4.4,
  fx_px: 550.4, fy_px: 550.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 68.2551561, lat_deg: 8.3229789, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: 68.2559875, lat_deg: 8.3230206, height_m: 7.6}
