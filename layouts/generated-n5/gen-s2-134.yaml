# Generated site 134 (seed 2): basin harbour, coast facing 167 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-134
description: 'Generated site 134 (seed 2): basin harbour, coast facing 167 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 134.2040785, lat_deg: -17.9950628}
land_file: gen-s2-134_land.geojson
domain: {lon_min_deg: 134.1941258, lat_min_deg: -18.0016711, lon_max_deg: 134.2140305, lat_max_deg: -17.9884538}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 286.6
    points:
    - [134.2012843, -17.9931878]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 134.2057538, lat_deg: -17.9913145, height_m: 34.0, yaw_deg: 201.2, pitch_deg: 7.7,
  fx_px: 1583.9, fy_px: 1583.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 134.2049085, lat_deg: -17.9913932, height_m: 25.8, yaw_deg: 179.5, pitch_deg: 3.9,
  fx_px: 748.1, fy_px: 748.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 134.2072584, lat_deg: -17.9908261, height_m: 16.9, yaw_deg: 150.3, pitch_deg: 4.0,
  fx_px: 1292.3, fy_px: 1292.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 134.2034085, lat_deg: -17.9940952, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 134.2029657, lat_deg: -17.9942294, height_m: 7.2}
