# Generated site 51 (seed 1): open harbour, coast facing 77 deg, 10 camera(s) and 4 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-051
description: 'Generated site 51 (seed 1): open harbour, coast facing 77 deg, 10 camera(s) and 4 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 145.5008566, lat_deg: -43.1962218}
land_file: gen-s1-051_land.geojson
domain: {lon_min_deg: 145.4883603, lat_min_deg: -43.205332, lon_max_deg: 145.5133491, lat_max_deg: -43.1871102}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.7
    points:
    - [145.499303, -43.1943695]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 145.4990153, lat_deg: -43.1981524, height_m: 32.2, yaw_deg: 109.3, pitch_deg: 7.6,
  fx_px: 738.8, fy_px: 738.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 145.4987575, lat_deg: -43.1981077, height_m: 33.1, yaw_deg: 103.7, pitch_deg: 7.2,
  fx_px: 1308.9, fy_px: 1308.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 145.4990782, lat_deg: -43.1983554, height_m: 30.9, yaw_deg: 102.0, pitch_deg: 6.7,
  fx_px: 1272.2, fy_px: 1272.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 145.4992384, lat_deg: -43.1982911, height_m: 34.2, yaw_deg: 99.8, pitch_deg: 7.7,
  fx_px: 1211.1, fy_px: 1211.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 145.4980766, lat_deg: -43.1940764, height_m: 26.2, yaw_deg: 96.4, pitch_deg: 1.6,
  fx_px: 489.0, fy_px: 489.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 145.4988341, lat_deg: -43.197058, height_m: 14.9, yaw_deg: 77.6, pitch_deg: 6.3,
  fx_px: 483.4, fy_px: 483.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 145.5005128, lat_deg: -43.2026566, height_m: 30.8, yaw_deg: 82.1, pitch_deg: 1.9,
  fx_px: 1347.4, fy_px: 1347.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 145.5006543, lat_deg: -43.2032977, height_m: 29.3, yaw_deg: 79.0, pitch_deg: 4.6,
  fx_px: 1769.2, fy_px: 1769.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 145.5002376, lat_deg: -43.2023269, height_m: 22.6, yaw_deg: 74.6, pitch_deg: 2.4,
  fx_px: 670.8, fy_px: 670.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 145.4981395, lat_deg: -43.1946905, height_m: 25.8, yaw_deg: 57.8, pitch_deg: 4.2,
  fx_px: 1668.9, fy_px: 1668.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 145.4981111, lat_deg: -43.1940137, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 145.5001755, lat_deg: -43.1942245, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: 145.498685, lat_deg: -43.1961073, height_m: 7.1}
- {type: lidar, name: lidar_4, lon_deg: 145.4985544, lat_deg: -43.1959689, height_m: 7.5}
