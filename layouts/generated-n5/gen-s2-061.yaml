# Generated site 61 (seed 2): basin harbour, coast facing 83 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-061
description: 'Generated site 61 (seed 2): basin harbour, coast facing 83 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -169.963335, lat_deg: 4.902159}
land_file: gen-s2-061_land.geojson
domain: {lon_min_deg: -169.9735071, lat_min_deg: 4.8941368, lon_max_deg: -169.9531627, lat_max_deg: 4.910181}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.7
    points:
    - [-169.9644467, 4.9055572]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -169.965067, lat_deg: 4.8986464, height_m: 29.2, yaw_deg: 85.5, pitch_deg: 2.7,
  fx_px: 1207.5, fy_px: 1207.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -169.9640957, lat_deg: 4.8960235, height_m: 19.3, yaw_deg: 56.8, pitch_deg: 4.3,
  fx_px: 527.4, fy_px: 527.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -169.9657345, lat_deg: 4.9076916, height_m: 26.5, yaw_deg: 64.7, pitch_deg: 3.1,
  fx_px: 738.3, fy_px: 738.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -169.9629474, lat_deg: 4.9072819, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -169.9628321, lat_deg: 4.9066075, height_m: 4.4}
