# Generated site 82 (seed 1): open harbour, coast facing 73 deg, 5 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-082
description: 'Generated site 82 (seed 1): open harbour, coast facing 73 deg, 5 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -157.1988489, lat_deg: -56.7707807}
land_file: gen-s1-082_land.geojson
domain: {lon_min_deg: -157.2161992, lat_min_deg: -56.7801247, lon_max_deg: -157.1815072, lat_max_deg: -56.7614342}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 269.9
    points:
    - [-157.2028616, -56.7675142]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -157.2050693, lat_deg: -56.7676752, height_m: 17.6, yaw_deg: 67.9, pitch_deg: 7.1,
  fx_px: 537.2, fy_px: 537.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -157.2052934, lat_deg: -56.7678412, height_m: 17.5, yaw_deg: 86.1, pitch_deg: 6.4,
  fx_px: 578.0, fy_px: 578.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -157.2070316, lat_deg: -56.7647548, height_m: 21.1, yaw_deg: 50.7, pitch_deg: 3.6,
  fx_px: 654.5, fy_px: 654.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -157.2052467, lat_deg: -56.7674805, height_m: 14.2, yaw_deg: 42.1, pitch_deg: 1.2,
  fx_px: 743.7, fy_px: 743.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -157.2006104, lat_deg: -56.7757346, height_m: 14.1, yaw_deg: 62.0, pitch_deg: 2.3,
  fx_px: 628.8, fy_px: 628.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -157.2010317, lat_deg: -56.7672093, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: -157.201397, lat_deg: -56.7672263, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: -157.2061933, lat_deg: -56.7663808, height_m: 7.2}
