# Generated site 81 (seed 0): estuary harbour, coast facing 94 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-081
description: 'Generated site 81 (seed 0): estuary harbour, coast facing 94 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -3.3331531, lat_deg: -31.5267049}
land_file: gen-s0-081_land.geojson
domain: {lon_min_deg: -3.343258, lat_min_deg: -31.5354484, lon_max_deg: -3.3230502, lat_max_deg: -31.5179606}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 162.1
    points:
    - [-3.3321741, -31.5278241]
    - [-3.3758662, -31.5253639]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -3.3353599, lat_deg: -31.5243941, height_m: 19.6, yaw_deg: 62.1, pitch_deg: 1.1,
  fx_px: 467.7, fy_px: 467.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -3.3355336, lat_deg: -31.5323005, height_m: 15.9, yaw_deg: 86.0, pitch_deg: 1.2,
  fx_px: 1437.0, fy_px: 1437.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -3.3353942, lat_deg: -31.5231903, height_m: 10.9, yaw_deg: 111.0, pitch_deg: 4.6,
  fx_px: 2408.3, fy_px: 2408.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -3.3354604, lat_deg: -31.5266276, height_m: 14.3, yaw_deg: 104.2, pitch_deg: 4.9,
  fx_px: 581.2, fy_px: 581.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -3.3358972, lat_deg: -31.533018, height_m: 25.9, yaw_deg: 105.5, pitch_deg: 4.0,
  fx_px: 539.1, fy_px: 539.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -3.3351629, lat_deg: -31.5310488, height_m: 12.3, yaw_deg: 88.2, pitch_deg: 6.2,
  fx_px: 583.3, fy_px: 583.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -3.3367652, lat_deg: -31.528444, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -3.332355, lat_deg: -31.5270168, height_m: 5.7}
