# Generated site 145 (seed 0): basin harbour, coast facing 335 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-145
description: 'Generated site 145 (seed 0): basin harbour, coast facing 335 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 117.343956, lat_deg: -5.4810026}
land_file: gen-s0-145_land.geojson
domain: {lon_min_deg: 117.3335113, lat_min_deg: -5.4888057, lon_max_deg: 117.3544005, lat_max_deg: -5.4731992}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 303.6
    points:
    - [117.3417461, -5.4835158]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 117.3393517, lat_deg: -5.4859049, height_m: 28.2, yaw_deg: 315.0, pitch_deg: 5.1,
  fx_px: 558.1, fy_px: 558.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 117.3402267, lat_deg: -5.485552, height_m: 14.7, yaw_deg: 354.5, pitch_deg: 4.3,
  fx_px: 601.4, fy_px: 601.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 117.3400018, lat_deg: -5.4855195, height_m: 18.0, yaw_deg: 352.9, pitch_deg: 7.9,
  fx_px: 2072.5, fy_px: 2072.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 117.3416629, lat_deg: -5.4848454, height_m: 21.9, yaw_deg: 5.1, pitch_deg: 5.4,
  fx_px: 1244.8, fy_px: 1244.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 117.3399529, lat_deg: -5.4829124, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: 117.3394096, lat_deg: -5.4832079, height_m: 6.7}
