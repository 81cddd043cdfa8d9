# Generated site 6 (seed 1): open harbour, coast facing 9 deg, 7 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-006
description: 'Generated site 6 (seed 1): open harbour, coast facing 9 deg, 7 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 149.2627378, lat_deg: 36.8171947}
land_file: gen-s1-006_land.geojson
domain: {lon_min_deg: 149.2486587, lat_min_deg: 36.8073531, lon_max_deg: 149.2768206, lat_max_deg: 36.8270345}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.3
    points:
    - [149.2634404, 36.8141972]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 149.2625604, lat_deg: 36.8133499, height_m: 18.7, yaw_deg: 20.4, pitch_deg: 2.7,
  fx_px: 1629.8, fy_px: 1629.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 149.2625451, lat_deg: 36.8129459, height_m: 20.2, yaw_deg: 14.7, pitch_deg: 1.8,
  fx_px: 1507.2, fy_px: 1507.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 149.2624794, lat_deg: 36.813334, height_m: 19.0, yaw_deg: 10.0, pitch_deg: 2.1,
  fx_px: 1590.5, fy_px: 1590.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 149.2678282, lat_deg: 36.8125802, height_m: 10.5, yaw_deg: 30.4, pitch_deg: 5.8,
  fx_px: 1685.5, fy_px: 1685.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 149.2606739, lat_deg: 36.8137531, height_m: 31.4, yaw_deg: 31.3, pitch_deg: 2.9,
  fx_px: 681.4, fy_px: 681.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 149.260383, lat_deg: 36.8137986, height_m: 20.9, yaw_deg: 9.8, pitch_deg: 7.7,
  fx_px: 762.0, fy_px: 762.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 149.2683954, lat_deg: 36.8124745, height_m: 33.9, yaw_deg: 20.3, pitch_deg: 2.6,
  fx_px: 502.5, fy_px: 502.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 149.2626032, lat_deg: 36.8133975, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: 149.2629471, lat_deg: 36.8131219, height_m: 5.5}
- {type: lidar, name: lidar_3, lon_deg: 149.2635907, lat_deg: 36.8149653, height_m: 7.4}
