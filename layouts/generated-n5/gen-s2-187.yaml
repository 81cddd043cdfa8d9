# Generated site 187 (seed 2): basin harbour, coast facing 69 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-187
description: 'Generated site 187 (seed 2): basin harbour, coast facing 69 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 6.3438295, lat_deg: 23.1402849}
land_file: gen-s2-187_land.geojson
domain: {lon_min_deg: 6.3311485, lat_min_deg: 23.1304529, lon_max_deg: 6.3565124, lat_max_deg: 23.1501159}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 300.7
    points:
    - [6.3399696, 23.1438962]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 6.3385897, lat_deg: 23.1432378, height_m: 21.6, yaw_deg: 60.4, pitch_deg: 4.0,
  fx_px: 1271.6, fy_px: 1271.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 6.3404081, lat_deg: 23.1374996, height_m: 9.3, yaw_deg: 68.7, pitch_deg: 6.0,
  fx_px: 645.4, fy_px: 645.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 6.3408078, lat_deg: 23.1358895, height_m: 30.9, yaw_deg: 70.7, pitch_deg: 5.7,
  fx_px: 2201.1, fy_px: 2201.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 6.341074, lat_deg: 23.1457394, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 6.340879, lat_deg: 23.146117, height_m: 5.2}
