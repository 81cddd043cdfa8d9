# Generated site 39 (seed 0): basin harbour, coast facing 41 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-039
description: 'Generated site 39 (seed 0): basin harbour, coast facing 41 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 84.3862375, lat_deg: -52.1655922}
land_file: gen-s0-039_land.geojson
domain: {lon_min_deg: 84.3720829, lat_min_deg: -52.1752762, lon_max_deg: 84.4003859, lat_max_deg: -52.1559065}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 318.8
    points:
    - [84.3842277, -52.1665124]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 84.388863, lat_deg: -52.1713441, height_m: 30.6, yaw_deg: 38.0, pitch_deg: 4.8,
  fx_px: 1806.8, fy_px: 1806.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 84.3792121, lat_deg: -52.1665054, height_m: 28.5, yaw_deg: 12.3, pitch_deg: 4.9,
  fx_px: 2457.6, fy_px: 2457.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 84.3829571, lat_deg: -52.1681697, height_m: 29.9, yaw_deg: 74.7, pitch_deg: 5.5,
  fx_px: 1614.8, fy_px: 1614.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 84.3842725, lat_deg: -52.1639489, height_m: 6.9}
