# Generated site 86 (seed 0): open harbour, coast facing 26 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-086
description: 'Generated site 86 (seed 0): open harbour, coast facing 26 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 46.3101335, lat_deg: 53.8032929}
land_file: gen-s0-086_land.geojson
domain: {lon_min_deg: 46.2947453, lat_min_deg: 53.7942736, lon_max_deg: 46.3255283, lat_max_deg: 53.8123102}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 239.2
    points:
    - [46.3117163, 53.799778]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 46.2989801, lat_deg: 53.8024435, height_m: 15.1, yaw_deg: 9.5, pitch_deg: 6.8,
  fx_px: 1411.9, fy_px: 1411.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 46.3038957, lat_deg: 53.8013499, height_m: 34.2, yaw_deg: 19.4, pitch_deg: 6.8,
  fx_px: 704.0, fy_px: 704.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 46.3122815, lat_deg: 53.8004769, height_m: 7.7}
