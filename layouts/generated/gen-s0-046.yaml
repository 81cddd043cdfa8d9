# Generated site 46 (seed 0): open harbour, coast facing 84 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-046
description: 'Generated site 46 (seed 0): open harbour, coast facing 84 deg, 6 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 9.8412298, lat_deg: 25.8764244}
land_file: gen-s0-046_land.geojson
domain: {lon_min_deg: 9.8311786, lat_min_deg: 25.8680186, lon_max_deg: 9.8512826, lat_max_deg: 25.8848295}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 265.5
    points:
    - [9.838636, 25.8726239]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 9.837463, lat_deg: 25.8722974, height_m: 11.6, yaw_deg: 92.3, pitch_deg: 1.6,
  fx_px: 1280.7, fy_px: 1280.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 9.8368127, lat_deg: 25.8734077, height_m: 31.6, yaw_deg: 77.7, pitch_deg: 2.9,
  fx_px: 524.9, fy_px: 524.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 9.8376137, lat_deg: 25.8716584, height_m: 17.3, yaw_deg: 118.4, pitch_deg: 5.6,
  fx_px: 2464.6, fy_px: 2464.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 9.8366895, lat_deg: 25.8736368, height_m: 22.1, yaw_deg: 119.2, pitch_deg: 4.4,
  fx_px: 2490.8, fy_px: 2490.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 9.8368113, lat_deg: 25.8736977, height_m: 14.0, yaw_deg: 62.0, pitch_deg: 3.4,
  fx_px: 1982.3, fy_px: 1982.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 9.8375333, lat_deg: 25.8707007, height_m: 9.1, yaw_deg: 74.5, pitch_deg: 3.1,
  fx_px: 672.4, fy_px: 672.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 9.8376344, lat_deg: 25.8710789, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: 9.8397532, lat_deg: 25.8727252, height_m: 6.5}
