# Generated site 124 (seed 0): basin harbour, coast facing 80 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-124
description: 'Generated site 124 (seed 0): basin harbour, coast facing 80 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 115.6782066, lat_deg: 51.2166748}
land_file: gen-s0-124_land.geojson
domain: {lon_min_deg: 115.6603422, lat_min_deg: 51.2081573, lon_max_deg: 115.6960776, lat_max_deg: 51.2251895}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 312.7
    points:
    - [115.6746397, 51.2202529]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 115.6739059, lat_deg: 51.2158588, height_m: 21.2, yaw_deg: 67.4, pitch_deg: 1.4,
  fx_px: 2387.2, fy_px: 2387.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 115.6743101, lat_deg: 51.214867, height_m: 17.4, yaw_deg: 73.6, pitch_deg: 3.5,
  fx_px: 1400.5, fy_px: 1400.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 115.6740788, lat_deg: 51.2156412, height_m: 33.7, yaw_deg: 60.6, pitch_deg: 5.5,
  fx_px: 1731.9, fy_px: 1731.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 115.6724966, lat_deg: 51.2201348, height_m: 27.3, yaw_deg: 77.7, pitch_deg: 2.7,
  fx_px: 2549.0, fy_px: 2549.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 115.6740229, lat_deg: 51.2167868, height_m: 18.6, yaw_deg: 68.4, pitch_deg: 5.2,
  fx_px: 454.6, fy_px: 454.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 115.676659, lat_deg: 51.2223706, height_m: 6.9}
