# Generated site 68 (seed 1): open harbour, coast facing 87 deg, 10 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-068
description: 'Generated site 68 (seed 1): open harbour, coast facing 87 deg, 10 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -145.7104015, lat_deg: -23.2815485}
land_file: gen-s1-068_land.geojson
domain: {lon_min_deg: -145.720121, lat_min_deg: -23.2896365, lon_max_deg: -145.7006832, lat_max_deg: -23.2734598}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.8
    points:
    - [-145.7111819, -23.2832424]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -145.7121037, lat_deg: -23.2777082, height_m: 29.0, yaw_deg: 115.5, pitch_deg: 7.4,
  fx_px: 1582.2, fy_px: 1582.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -145.7120937, lat_deg: -23.2780589, height_m: 30.5, yaw_deg: 99.5, pitch_deg: 6.5,
  fx_px: 1918.4, fy_px: 1918.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -145.7124744, lat_deg: -23.2780636, height_m: 26.1, yaw_deg: 113.6, pitch_deg: 7.3,
  fx_px: 1346.3, fy_px: 1346.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -145.7121024, lat_deg: -23.2811741, height_m: 25.8, yaw_deg: 110.4, pitch_deg: 2.0,
  fx_px: 1620.3, fy_px: 1620.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -145.7119589, lat_deg: -23.2812105, height_m: 23.1, yaw_deg: 108.7, pitch_deg: 2.9,
  fx_px: 1653.7, fy_px: 1653.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -145.7121505, lat_deg: -23.2785662, height_m: 24.2, yaw_deg: 107.8, pitch_deg: 5.8,
  fx_px: 2539.6, fy_px: 2539.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -145.7120884, lat_deg: -23.2871519, height_m: 31.5, yaw_deg: 69.1, pitch_deg: 4.8,
  fx_px: 468.6, fy_px: 468.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -145.7120832, lat_deg: -23.2863173, height_m: 16.6, yaw_deg: 92.7, pitch_deg: 4.0,
  fx_px: 1874.6, fy_px: 1874.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -145.7122633, lat_deg: -23.2791762, height_m: 29.7, yaw_deg: 61.3, pitch_deg: 7.7,
  fx_px: 697.6, fy_px: 697.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -145.7119799, lat_deg: -23.2838141, height_m: 11.0, yaw_deg: 78.9, pitch_deg: 1.5,
  fx_px: 1677.6, fy_px: 1677.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -145.7119536, lat_deg: -23.2827391, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: -145.7105693, lat_deg: -23.2832113, height_m: 7.8}
- {type: lidar, name: lidar_3, lon_deg: -145.7120118, lat_deg: -23.2857211, height_m: 4.2}
- {type: lidar, name: lidar_4, lon_deg: -145.7119094, lat_deg: -23.2829584, height_m: 6.7}
- {type: lidar, name: lidar_5, lon_deg: -145.7121056, lat_deg: -23.2826812, height_m: 6.3}
