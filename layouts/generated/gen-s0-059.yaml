# Generated site 59 (seed 0): open harbour, coast facing 105 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-059
description: 'Generated site 59 (seed 0): open harbour, coast facing 105 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 127.6004163, lat_deg: 4.9071571}
land_file: gen-s0-059_land.geojson
domain: {lon_min_deg: 127.5907174, lat_min_deg: 4.8982449, lon_max_deg: 127.6101155, lat_max_deg: 4.9160692}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.9
    points:
    - [127.5990951, 4.9075626]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 127.5997828, lat_deg: 4.9143193, height_m: 16.0, yaw_deg: 76.1, pitch_deg: 2.5,
  fx_px: 530.3, fy_px: 530.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 127.5988606, lat_deg: 4.9107169, height_m: 10.7, yaw_deg: 123.7, pitch_deg: 7.0,
  fx_px: 574.8, fy_px: 574.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 127.5989148, lat_deg: 4.9102096, height_m: 10.8, yaw_deg: 135.7, pitch_deg: 5.1,
  fx_px: 600.1, fy_px: 600.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 127.5960269, lat_deg: 4.9023901, height_m: 28.7, yaw_deg: 86.8, pitch_deg: 3.4,
  fx_px: 1285.2, fy_px: 1285.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 127.5984929, lat_deg: 4.9082929, height_m: 6.5}
