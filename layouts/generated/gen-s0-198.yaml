# Generated site 198 (seed 0): basin harbour, coast facing 181 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-198
description: 'Generated site 198 (seed 0): basin harbour, coast facing 181 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -116.2105069, lat_deg: -52.1098063}
land_file: gen-s0-198_land.geojson
domain: {lon_min_deg: -116.2289479, lat_min_deg: -52.118702, lon_max_deg: -116.1920732, lat_max_deg: -52.1009077}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 235.3
    points:
    - [-116.2175668, -52.1076394]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -116.2142301, lat_deg: -52.1064887, height_m: 34.0, yaw_deg: 160.8, pitch_deg: 1.4,
  fx_px: 2074.3, fy_px: 2074.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -116.218431, lat_deg: -52.1066449, height_m: 13.9, yaw_deg: 165.1, pitch_deg: 1.9,
  fx_px: 622.8, fy_px: 622.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -116.2100528, lat_deg: -52.1067029, height_m: 20.0, yaw_deg: 172.6, pitch_deg: 7.5,
  fx_px: 1660.3, fy_px: 1660.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -116.215562, lat_deg: -52.1089367, height_m: 5.3}
