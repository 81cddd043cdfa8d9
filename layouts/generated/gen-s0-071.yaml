# Generated site 71 (seed 0): basin harbour, coast facing 223 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-071
description: 'Generated site 71 (seed 0): basin harbour, coast facing 223 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 75.5305244, lat_deg: -34.679248}
land_file: gen-s0-071_land.geojson
domain: {lon_min_deg: 75.516712, lat_min_deg: -34.6882856, lon_max_deg: 75.5443338, lat_max_deg: -34.6702089}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 322.9
    points:
    - [75.5319108, -34.677343]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 75.5389749, lat_deg: -34.6789975, height_m: 16.7, yaw_deg: 226.9, pitch_deg: 4.6,
  fx_px: 583.3, fy_px: 583.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 75.5422241, lat_deg: -34.6819224, height_m: 21.2, yaw_deg: 227.1, pitch_deg: 4.7,
  fx_px: 1413.4, fy_px: 1413.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 75.5388382, lat_deg: -34.6788678, height_m: 16.1, yaw_deg: 214.6, pitch_deg: 6.0,
  fx_px: 488.0, fy_px: 488.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 75.5416939, lat_deg: -34.6811964, height_m: 32.0, yaw_deg: 191.9, pitch_deg: 7.6,
  fx_px: 1722.2, fy_px: 1722.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 75.5291133, lat_deg: -34.6713859, height_m: 25.5, yaw_deg: 255.6, pitch_deg: 6.5,
  fx_px: 1802.6, fy_px: 1802.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 75.539967, lat_deg: -34.6797529, height_m: 32.8, yaw_deg: 247.2, pitch_deg: 1.4,
  fx_px: 511.4, fy_px: 511.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 75.5317924, lat_deg: -34.6799455, height_m: 7.9}
