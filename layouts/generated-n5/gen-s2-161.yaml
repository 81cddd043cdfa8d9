# Generated site 161 (seed 2): basin harbour, coast facing 204 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-161
description: 'Generated site 161 (seed 2): basin harbour, coast facing 204 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 55.7950881, lat_deg: -30.5543306}
land_file: gen-s2-161_land.geojson
domain: {lon_min_deg: 55.7841164, lat_min_deg: -30.5637873, lon_max_deg: 55.8060576, lat_max_deg: -30.5448728}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 300.8
    points:
    - [55.7986407, -30.5525037]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 55.801033, lat_deg: -30.5513335, height_m: 29.2, yaw_deg: 176.2, pitch_deg: 2.9,
  fx_px: 1559.3, fy_px: 1559.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 55.7967134, lat_deg: -30.5492056, height_m: 32.7, yaw_deg: 207.0, pitch_deg: 1.9,
  fx_px: 1950.4, fy_px: 1950.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 55.7948541, lat_deg: -30.5485645, height_m: 20.7, yaw_deg: 236.2, pitch_deg: 1.9,
  fx_px: 596.9, fy_px: 596.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 55.7985547, lat_deg: -30.554695, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 55.7991637, lat_deg: -30.5548915, height_m: 4.9}
