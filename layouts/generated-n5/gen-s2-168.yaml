# Generated site 168 (seed 2): basin harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-168
description: 'Generated site 168 (seed 2): basin harbour, coast facing 139 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -66.7856151, lat_deg: -16.6867677}
land_file: gen-s2-168_land.geojson
domain: {lon_min_deg: -66.796323, lat_min_deg: -16.6935846, lon_max_deg: -66.774908, lat_max_deg: -16.6799502}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 305.9
    points:
    - [-66.7883122, -16.6838184]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -66.7899938, lat_deg: -16.6836093, height_m: 23.1, yaw_deg: 146.4, pitch_deg: 7.8,
  fx_px: 1453.0, fy_px: 1453.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -66.7915307, lat_deg: -16.6851523, height_m: 20.8, yaw_deg: 148.5, pitch_deg: 3.5,
  fx_px: 1584.6, fy_px: 1584.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -66.7911636, lat_deg: -16.6847956, height_m: 10.0, yaw_deg: 120.0, pitch_deg: 3.4,
  fx_px: 532.5, fy_px: 532.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -66.786142, lat_deg: -16.6839026, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: -66.7858356, lat_deg: -16.6835952, height_m: 5.1}
