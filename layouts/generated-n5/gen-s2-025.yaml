# Generated site 25 (seed 2): open harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-025
description: 'Generated site 25 (seed 2): open harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 87.1916238, lat_deg: -20.1595032}
land_file: gen-s2-025_land.geojson
domain: {lon_min_deg: 87.1822139, lat_min_deg: -20.1668546, lon_max_deg: 87.2010329, lat_max_deg: -20.1521513}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 209.8
    points:
    - [87.1940182, -20.1625752]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 87.1895104, lat_deg: -20.1599721, height_m: 23.4, yaw_deg: 64.7, pitch_deg: 2.7,
  fx_px: 1488.0, fy_px: 1488.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 87.1929395, lat_deg: -20.1627284, height_m: 32.3, yaw_deg: 24.0, pitch_deg: 7.8,
  fx_px: 712.3, fy_px: 712.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 87.1878276, lat_deg: -20.1591409, height_m: 27.2, yaw_deg: 43.4, pitch_deg: 4.2,
  fx_px: 2454.9, fy_px: 2454.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 87.1931886, lat_deg: -20.162854, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: 87.1942876, lat_deg: -20.1621296, height_m: 7.6}
