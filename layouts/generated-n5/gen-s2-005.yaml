# Generated site 5 (seed 2): open harbour, coast facing 75 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-005
description: 'Generated site 5 (seed 2): open harbour, coast facing 75 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 63.9108411, lat_deg: 1.6765152}
land_file: gen-s2-005_land.geojson
domain: {lon_min_deg: 63.8998035, lat_min_deg: 1.6666491, lon_max_deg: 63.9218787, lat_max_deg: 1.6863813}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 237.3
    points:
    - [63.9097715, 1.676722]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 63.9095722, lat_deg: 1.6717916, height_m: 17.3, yaw_deg: 97.5, pitch_deg: 6.8,
  fx_px: 743.0, fy_px: 743.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 63.9086028, lat_deg: 1.6782946, height_m: 32.8, yaw_deg: 87.9, pitch_deg: 1.9,
  fx_px: 2399.5, fy_px: 2399.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 63.9103476, lat_deg: 1.6695893, height_m: 18.4, yaw_deg: 86.5, pitch_deg: 6.7,
  fx_px: 676.9, fy_px: 676.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 63.9087856, lat_deg: 1.6770117, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: 63.9105016, lat_deg: 1.6769242, height_m: 7.6}
