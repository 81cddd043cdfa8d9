# Generated site 26 (seed 1): open harbour, coast facing 157 deg, 7 camera(s) and 5 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-026
description: 'Generated site 26 (seed 1): open harbour, coast facing 157 deg, 7 camera(s) and 5 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -56.2765675, lat_deg: 51.1040826}
land_file: gen-s1-026_land.geojson
domain: {lon_min_deg: -56.2904723, lat_min_deg: 51.095735, lon_max_deg: -56.2626576, lat_max_deg: 51.1124285}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 228.1
    points:
    - [-56.2817315, 51.1066858]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -56.2732298, lat_deg: 51.109681, height_m: 10.8, yaw_deg: 145.1, pitch_deg: 3.1,
  fx_px: 1453.2, fy_px: 1453.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -56.2727139, lat_deg: 51.1098513, height_m: 13.1, yaw_deg: 145.7, pitch_deg: 3.3,
  fx_px: 1642.0, fy_px: 1642.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -56.2736026, lat_deg: 51.1096965, height_m: 8.3, yaw_deg: 146.0, pitch_deg: 3.9,
  fx_px: 1734.4, fy_px: 1734.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -56.273571, lat_deg: 51.1096872, height_m: 10.7, yaw_deg: 144.6, pitch_deg: 3.8,
  fx_px: 1254.7, fy_px: 1254.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -56.2707383, lat_deg: 51.1101473, height_m: 18.2, yaw_deg: 135.1, pitch_deg: 3.1,
  fx_px: 457.7, fy_px: 457.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -56.2884064, lat_deg: 51.1053609, height_m: 24.5, yaw_deg: 126.0, pitch_deg: 4.9,
  fx_px: 1554.9, fy_px: 1554.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -56.2693064, lat_deg: 51.1104919, height_m: 23.2, yaw_deg: 149.9, pitch_deg: 5.0,
  fx_px: 605.0, fy_px: 605.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -56.2813065, lat_deg: 51.1060663, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: -56.2815062, lat_deg: 51.1062449, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: -56.2814435, lat_deg: 51.1076264, height_m: 5.8}
- {type: lidar, name: lidar_4, lon_deg: -56.2861413, lat_deg: 51.1057784, height_m: 7.1}
- {type: lidar, name: lidar_5, lon_deg: -56.2814372, lat_deg: 51.1074608, height_m: 4.1}
