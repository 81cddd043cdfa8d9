# Generated site 9 (seed 0): basin harbour, coast facing 57 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-009
description: 'Generated site 9 (seed 0): basin harbour, coast facing 57 deg, 4 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 174.6243974, lat_deg: -31.784084}
land_file: gen-s0-009_land.geojson
domain: {lon_min_deg: 174.6120669, lat_min_deg: -31.7937272, lon_max_deg: 174.6367254, lat_max_deg: -31.7744395}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 286.8
    points:
    - [174.6239461, -31.7896061]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 174.6251829, lat_deg: -31.7925602, height_m: 8.0, yaw_deg: 67.0, pitch_deg: 4.0,
  fx_px: 712.7, fy_px: 712.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 174.6213062, lat_deg: -31.7880072, height_m: 25.1, yaw_deg: 88.6, pitch_deg: 1.2,
  fx_px: 2213.6, fy_px: 2213.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 174.6225429, lat_deg: -31.7896111, height_m: 26.5, yaw_deg: 41.2, pitch_deg: 6.8,
  fx_px: 636.6, fy_px: 636.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 174.6236045, lat_deg: -31.7909446, height_m: 27.9, yaw_deg: 41.8, pitch_deg: 3.7,
  fx_px: 2210.1, fy_px: 2210.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 174.6244815, lat_deg: -31.787841, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 174.6240894, lat_deg: -31.7873901, height_m: 4.5}
