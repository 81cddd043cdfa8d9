# Generated site 163 (seed 0): basin harbour, coast facing 7 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-163
description: 'Generated site 163 (seed 0): basin harbour, coast facing 7 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -62.5513398, lat_deg: -54.937125}
land_file: gen-s0-163_land.geojson
domain: {lon_min_deg: -62.567974, lat_min_deg: -54.9469894, lon_max_deg: -62.5347138, lat_max_deg: -54.9272584}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 259.9
    points:
    - [-62.5570051, -54.9397596]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -62.5555773, lat_deg: -54.9412046, height_m: 23.1, yaw_deg: 13.4, pitch_deg: 7.3,
  fx_px: 1558.4, fy_px: 1558.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -62.5644758, lat_deg: -54.9407285, height_m: 26.5, yaw_deg: 338.8, pitch_deg: 6.9,
  fx_px: 543.3, fy_px: 543.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -62.5500959, lat_deg: -54.9415042, height_m: 15.7, yaw_deg: 28.5, pitch_deg: 7.6,
  fx_px: 1174.1, fy_px: 1174.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -62.5410037, lat_deg: -54.9424929, height_m: 11.7, yaw_deg: 24.6, pitch_deg: 3.1,
  fx_px: 2496.4, fy_px: 2496.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -62.5581177, lat_deg: -54.9382344, height_m: 7.1}
