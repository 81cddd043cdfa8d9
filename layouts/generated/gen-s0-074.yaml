# Generated site 74 (seed 0): open harbour, coast facing 49 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-074
description: 'Generated site 74 (seed 0): open harbour, coast facing 49 deg, 6 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -171.4078921, lat_deg: 2.720055}
land_file: gen-s0-074_land.geojson
domain: {lon_min_deg: -171.4194521, lat_min_deg: 2.7114338, lon_max_deg: -171.396332, lat_max_deg: 2.7286761}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 256.5
    points:
    - [-171.4073839, 2.7152116]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -171.4107919, lat_deg: 2.7169774, height_m: 25.3, yaw_deg: 67.8, pitch_deg: 7.9,
  fx_px: 732.1, fy_px: 732.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -171.4111626, lat_deg: 2.7172403, height_m: 22.4, yaw_deg: 65.2, pitch_deg: 4.5,
  fx_px: 1781.4, fy_px: 1781.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -171.4076026, lat_deg: 2.7141414, height_m: 26.6, yaw_deg: 72.4, pitch_deg: 7.0,
  fx_px: 1311.8, fy_px: 1311.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -171.413057, lat_deg: 2.7198726, height_m: 13.6, yaw_deg: 21.0, pitch_deg: 3.3,
  fx_px: 1807.8, fy_px: 1807.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -171.413302, lat_deg: 2.7205521, height_m: 8.0, yaw_deg: 38.3, pitch_deg: 2.2,
  fx_px: 2348.7, fy_px: 2348.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -171.410371, lat_deg: 2.7165212, height_m: 17.0, yaw_deg: 74.9, pitch_deg: 2.9,
  fx_px: 2124.8, fy_px: 2124.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -171.4085283, lat_deg: 2.7149299, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -171.4066818, lat_deg: 2.7158256, height_m: 6.1}
