# Generated site 64 (seed 0): estuary harbour, coast facing 346 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-064
description: 'Generated site 64 (seed 0): estuary harbour, coast facing 346 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -158.5872304, lat_deg: -16.6859383}
land_file: gen-s0-064_land.geojson
domain: {lon_min_deg: -158.5969244, lat_min_deg: -16.6938781, lon_max_deg: -158.5775371, lat_max_deg: -16.677998}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.3
    points:
    - [-158.5854204, -16.6859714]
    - [-158.575332, -16.7240548]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -158.589418, lat_deg: -16.6889306, height_m: 34.5, yaw_deg: 328.9, pitch_deg: 3.0,
  fx_px: 1446.6, fy_px: 1446.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -158.5891946, lat_deg: -16.6890202, height_m: 16.8, yaw_deg: 332.0, pitch_deg: 6.8,
  fx_px: 684.6, fy_px: 684.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -158.5877651, lat_deg: -16.6888392, height_m: 23.0, yaw_deg: 1.3, pitch_deg: 3.0,
  fx_px: 1913.0, fy_px: 1913.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -158.5897148, lat_deg: -16.6891571, height_m: 34.4, yaw_deg: 14.8, pitch_deg: 1.3,
  fx_px: 1527.0, fy_px: 1527.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -158.586234, lat_deg: -16.6882485, height_m: 28.3, yaw_deg: 8.8, pitch_deg: 3.7,
  fx_px: 562.8, fy_px: 562.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -158.5837831, lat_deg: -16.6889628, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: -158.5860961, lat_deg: -16.6863521, height_m: 5.3}
