# Generated site 46 (seed 2): basin harbour, coast facing 57 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-046
description: 'Generated site 46 (seed 2): basin harbour, coast facing 57 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 22.5692328, lat_deg: 9.2500731}
land_file: gen-s2-046_land.geojson
domain: {lon_min_deg: 22.5605603, lat_min_deg: 9.2427496, lon_max_deg: 22.5779057, lat_max_deg: 9.2573964}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 272.4
    points:
    - [22.565372, 9.2507992]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 22.5647943, lat_deg: 9.2492756, height_m: 33.7, yaw_deg: 42.1, pitch_deg: 6.5,
  fx_px: 1149.9, fy_px: 1149.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 22.5691198, lat_deg: 9.2434052, height_m: 19.6, yaw_deg: 70.7, pitch_deg: 5.1,
  fx_px: 2180.9, fy_px: 2180.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 22.5644738, lat_deg: 9.2502734, height_m: 31.0, yaw_deg: 78.3, pitch_deg: 2.0,
  fx_px: 569.2, fy_px: 569.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 22.5655314, lat_deg: 9.2528933, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: 22.5659235, lat_deg: 9.2523589, height_m: 4.4}
