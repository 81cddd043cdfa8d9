# Generated site 107 (seed 2): open harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-107
description: 'Generated site 107 (seed 2): open harbour, coast facing 30 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 161.2580048, lat_deg: 50.33667}
land_file: gen-s2-107_land.geojson
domain: {lon_min_deg: 161.2432232, lat_min_deg: 50.3286027, lon_max_deg: 161.2727914, lat_max_deg: 50.3447355}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 243.2
    points:
    - [161.253213, 50.3357079]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 161.248965, lat_deg: 50.336315, height_m: 12.4, yaw_deg: 52.6, pitch_deg: 2.6,
  fx_px: 1766.1, fy_px: 1766.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 161.2481055, lat_deg: 50.3365899, height_m: 34.2, yaw_deg: 20.7, pitch_deg: 4.8,
  fx_px: 1845.2, fy_px: 1845.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 161.2552528, lat_deg: 50.3335106, height_m: 13.8, yaw_deg: 38.8, pitch_deg: 4.3,
  fx_px: 2613.8, fy_px: 2613.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 161.2517624, lat_deg: 50.3351702, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: 161.2538413, lat_deg: 50.3364117, height_m: 5.3}
