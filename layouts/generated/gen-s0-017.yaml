# Generated site 17 (seed 0): basin harbour, coast facing 160 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-017
description: 'Generated site 17 (seed 0): basin harbour, coast facing 160 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 135.5993204, lat_deg: 36.8630795}
land_file: gen-s0-017_land.geojson
domain: {lon_min_deg: 135.5884898, lat_min_deg: 36.8540542, lon_max_deg: 135.6101535, lat_max_deg: 36.8721038}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 281.5
    points:
    - [135.5944647, 36.8639987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 135.595714, lat_deg: 36.8652976, height_m: 32.3, yaw_deg: 155.1, pitch_deg: 6.1,
  fx_px: 2503.5, fy_px: 2503.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 135.6042243, lat_deg: 36.8684177, height_m: 24.4, yaw_deg: 150.4, pitch_deg: 3.1,
  fx_px: 1184.4, fy_px: 1184.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 135.5968157, lat_deg: 36.8657441, height_m: 12.7, yaw_deg: 143.7, pitch_deg: 7.6,
  fx_px: 2301.4, fy_px: 2301.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 135.5913356, lat_deg: 36.8648202, height_m: 10.1, yaw_deg: 157.7, pitch_deg: 2.0,
  fx_px: 581.1, fy_px: 581.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 135.5964393, lat_deg: 36.8630495, height_m: 4.9}
