# Generated site 96 (seed 2): open harbour, coast facing 44 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-096
description: 'Generated site 96 (seed 2): open harbour, coast facing 44 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 68.3579752, lat_deg: 56.2428601}
land_file: gen-s2-096_land.geojson
domain: {lon_min_deg: 68.3407419, lat_min_deg: 56.2350924, lon_max_deg: 68.3752155, lat_max_deg: 56.2506253}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.2
    points:
    - [68.3616908, 56.2397152]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 68.3521922, lat_deg: 56.24315, height_m: 8.9, yaw_deg: 31.6, pitch_deg: 7.1,
  fx_px: 1460.3, fy_px: 1460.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 68.354307, lat_deg: 56.2425263, height_m: 31.0, yaw_deg: 21.3, pitch_deg: 7.7,
  fx_px: 1262.0, fy_px: 1262.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 68.3506016, lat_deg: 56.2438076, height_m: 19.8, yaw_deg: 30.3, pitch_deg: 2.1,
  fx_px: 1944.9, fy_px: 1944.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 68.3601528, lat_deg: 56.2396033, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: 68.3623868, lat_deg: 56.240117, height_m: 5.3}
