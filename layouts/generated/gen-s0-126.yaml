# Generated site 126 (seed 0): basin harbour, coast facing 285 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-126
description: 'Generated site 126 (seed 0): basin harbour, coast facing 285 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -138.7839928, lat_deg: -34.1870196}
land_file: gen-s0-126_land.geojson
domain: {lon_min_deg: -138.7961695, lat_min_deg: -34.1935504, lon_max_deg: -138.771818, lat_max_deg: -34.1804877}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.7
    points:
    - [-138.7820179, -34.1865339]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -138.7800325, lat_deg: -34.1873999, height_m: 20.2, yaw_deg: 305.4, pitch_deg: 3.5,
  fx_px: 746.9, fy_px: 746.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -138.7800628, lat_deg: -34.1850977, height_m: 19.1, yaw_deg: 292.5, pitch_deg: 5.1,
  fx_px: 511.0, fy_px: 511.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -138.7802476, lat_deg: -34.1877682, height_m: 34.9, yaw_deg: 254.4, pitch_deg: 4.2,
  fx_px: 1341.7, fy_px: 1341.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -138.7815649, lat_deg: -34.1900084, height_m: 25.9, yaw_deg: 288.3, pitch_deg: 3.5,
  fx_px: 547.6, fy_px: 547.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -138.7794395, lat_deg: -34.1828727, height_m: 31.0, yaw_deg: 290.3, pitch_deg: 6.0,
  fx_px: 457.1, fy_px: 457.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -138.779975, lat_deg: -34.1839673, height_m: 24.1, yaw_deg: 257.0, pitch_deg: 1.5,
  fx_px: 2079.3, fy_px: 2079.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -138.7845509, lat_deg: -34.1866334, height_m: 7.3}
