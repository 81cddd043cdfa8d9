# Generated site 95 (seed 0): open harbour, coast facing 106 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-095
description: 'Generated site 95 (seed 0): open harbour, coast facing 106 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -35.2909405, lat_deg: -33.213679}
land_file: gen-s0-095_land.geojson
domain: {lon_min_deg: -35.3034798, lat_min_deg: -33.2213835, lon_max_deg: -35.2784034, lat_max_deg: -33.2059731}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 205.1
    points:
    - [-35.2950205, -33.2126616]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -35.2935978, lat_deg: -33.2076785, height_m: 8.5, yaw_deg: 122.1, pitch_deg: 4.3,
  fx_px: 1660.7, fy_px: 1660.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -35.2960195, lat_deg: -33.2142682, height_m: 10.3, yaw_deg: 72.0, pitch_deg: 3.1,
  fx_px: 2121.9, fy_px: 2121.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -35.2934703, lat_deg: -33.2074407, height_m: 18.1, yaw_deg: 88.1, pitch_deg: 5.3,
  fx_px: 1363.9, fy_px: 1363.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -35.2956196, lat_deg: -33.2120376, height_m: 21.3, yaw_deg: 113.9, pitch_deg: 7.5,
  fx_px: 1908.8, fy_px: 1908.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -35.2934318, lat_deg: -33.2072635, height_m: 9.0, yaw_deg: 79.4, pitch_deg: 5.1,
  fx_px: 503.9, fy_px: 503.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -35.2942992, lat_deg: -33.2087946, height_m: 32.7, yaw_deg: 86.7, pitch_deg: 5.8,
  fx_px: 2019.5, fy_px: 2019.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -35.2960809, lat_deg: -33.2159509, height_m: 16.5, yaw_deg: 77.9, pitch_deg: 4.7,
  fx_px: 1479.0, fy_px: 1479.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -35.29552, lat_deg: -33.2119825, height_m: 6.1}
