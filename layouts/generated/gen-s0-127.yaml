# Generated site 127 (seed 0): open harbour, coast facing 192 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-127
description: 'Generated site 127 (seed 0): open harbour, coast facing 192 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 79.5002939, lat_deg: -14.5609276}
land_file: gen-s0-127_land.geojson
domain: {lon_min_deg: 79.4898239, lat_min_deg: -14.569281, lon_max_deg: 79.5107631, lat_max_deg: -14.5525738}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 265.0
    points:
    - [79.4968403, -14.5586779]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 79.4979042, lat_deg: -14.5578165, height_m: 21.3, yaw_deg: 224.8, pitch_deg: 5.7,
  fx_px: 2048.3, fy_px: 2048.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 79.5053655, lat_deg: -14.5595571, height_m: 17.1, yaw_deg: 172.7, pitch_deg: 4.4,
  fx_px: 1233.6, fy_px: 1233.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 79.4948769, lat_deg: -14.5567772, height_m: 30.3, yaw_deg: 187.9, pitch_deg: 1.7,
  fx_px: 2559.7, fy_px: 2559.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 79.4988095, lat_deg: -14.5582476, height_m: 34.6, yaw_deg: 223.4, pitch_deg: 3.7,
  fx_px: 2580.7, fy_px: 2580.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 79.5046788, lat_deg: -14.5595243, height_m: 13.8, yaw_deg: 179.7, pitch_deg: 4.7,
  fx_px: 711.1, fy_px: 711.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 79.4973788, lat_deg: -14.5576561, height_m: 28.2, yaw_deg: 210.9, pitch_deg: 3.6,
  fx_px: 1481.0, fy_px: 1481.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 79.4976346, lat_deg: -14.5576918, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 79.4966155, lat_deg: -14.5596665, height_m: 5.9}
