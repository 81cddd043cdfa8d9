# Generated site 0 (seed 0): open harbour, coast facing 329 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-000
description: 'Generated site 0 (seed 0): open harbour, coast facing 329 deg, 5 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -82.876783, lat_deg: -55.0831771}
land_file: gen-s0-000_land.geojson
domain: {lon_min_deg: -82.8909828, lat_min_deg: -55.0923863, lon_max_deg: -82.8625898, lat_max_deg: -55.0739663}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 240.6
    points:
    - [-82.8796211, -55.0861865]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -82.8657928, lat_deg: -55.0831828, height_m: 18.4, yaw_deg: 338.9, pitch_deg: 8.0,
  fx_px: 722.4, fy_px: 722.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -82.8848144, lat_deg: -55.0888387, height_m: 18.5, yaw_deg: 339.1, pitch_deg: 1.9,
  fx_px: 660.5, fy_px: 660.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -82.8791306, lat_deg: -55.087055, height_m: 32.0, yaw_deg: 315.3, pitch_deg: 7.5,
  fx_px: 1273.8, fy_px: 1273.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -82.8709313, lat_deg: -55.0847688, height_m: 17.1, yaw_deg: 316.1, pitch_deg: 3.7,
  fx_px: 741.4, fy_px: 741.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -82.882922, lat_deg: -55.0881291, height_m: 30.5, yaw_deg: 337.2, pitch_deg: 6.5,
  fx_px: 2268.2, fy_px: 2268.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -82.880336, lat_deg: -55.0855148, height_m: 5.0}
