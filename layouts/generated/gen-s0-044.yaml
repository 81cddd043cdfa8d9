# Generated site 44 (seed 0): basin harbour, coast facing 13 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-044
description: 'Generated site 44 (seed 0): basin harbour, coast facing 13 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 66.9678095, lat_deg: -4.6653184}
land_file: gen-s0-044_land.geojson
domain: {lon_min_deg: 66.9580981, lat_min_deg: -4.67177, lon_max_deg: 66.9775207, lat_max_deg: -4.6588666}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 293.3
    points:
    - [66.9673028, -4.6655074]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 66.9676838, lat_deg: -4.6669843, height_m: 18.0, yaw_deg: 346.0, pitch_deg: 3.1,
  fx_px: 1732.1, fy_px: 1732.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 66.9671132, lat_deg: -4.6670762, height_m: 21.4, yaw_deg: 352.1, pitch_deg: 6.0,
  fx_px: 1769.5, fy_px: 1769.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 66.9664962, lat_deg: -4.6668587, height_m: 16.5, yaw_deg: 30.3, pitch_deg: 2.6,
  fx_px: 1153.4, fy_px: 1153.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 66.9673131, lat_deg: -4.6669239, height_m: 8.6, yaw_deg: 4.3, pitch_deg: 4.3,
  fx_px: 1160.4, fy_px: 1160.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 66.9717847, lat_deg: -4.6681652, height_m: 20.4, yaw_deg: 47.7, pitch_deg: 3.5,
  fx_px: 2469.5, fy_px: 2469.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 66.970213, lat_deg: -4.6676032, height_m: 23.0, yaw_deg: 2.7, pitch_deg: 7.2,
  fx_px: 506.4, fy_px: 506.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 66.9667553, lat_deg: -4.6636047, height_m: 5.8}
