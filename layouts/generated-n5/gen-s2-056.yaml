# Generated site 56 (seed 2): basin harbour, coast facing 327 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-056
description: 'Generated site 56 (seed 2): basin harbour, coast facing 327 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 51.0771366, lat_deg: -57.9435004}
land_file: gen-s2-056_land.geojson
domain: {lon_min_deg: 51.0583509, lat_min_deg: -57.9517907, lon_max_deg: 51.0959136, lat_max_deg: -57.9352072}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 323.4
    points:
    - [51.084406, -57.9451615]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 51.0889294, lat_deg: -57.9457335, height_m: 9.5, yaw_deg: 302.3, pitch_deg: 2.8,
  fx_px: 679.8, fy_px: 679.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 51.0723034, lat_deg: -57.9513135, height_m: 25.2, yaw_deg: 309.1, pitch_deg: 3.3,
  fx_px: 658.5, fy_px: 658.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 51.0828108, lat_deg: -57.9473456, height_m: 29.1, yaw_deg: 304.9, pitch_deg: 3.4,
  fx_px: 688.7, fy_px: 688.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 51.0796296, lat_deg: -57.9448896, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 51.0805478, lat_deg: -57.9445332, height_m: 5.0}
