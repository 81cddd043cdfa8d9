# Generated site 90 (seed 0): basin harbour, coast facing 65 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-090
description: 'Generated site 90 (seed 0): basin harbour, coast facing 65 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -57.3790474, lat_deg: -34.1976042}
land_file: gen-s0-090_land.geojson
domain: {lon_min_deg: -57.3909891, lat_min_deg: -34.2040212, lon_max_deg: -57.3671075, lat_max_deg: -34.1911861}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 269.8
    points:
    - [-57.3811116, -34.2015293]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -57.3857111, lat_deg: -34.1950738, height_m: 31.2, yaw_deg: 82.2, pitch_deg: 5.8,
  fx_px: 689.5, fy_px: 689.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -57.3809941, lat_deg: -34.2037451, height_m: 30.6, yaw_deg: 49.4, pitch_deg: 3.4,
  fx_px: 2604.2, fy_px: 2604.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -57.3825781, lat_deg: -34.2014438, height_m: 30.4, yaw_deg: 48.6, pitch_deg: 1.2,
  fx_px: 1194.5, fy_px: 1194.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -57.3824887, lat_deg: -34.2018207, height_m: 11.4, yaw_deg: 33.6, pitch_deg: 3.4,
  fx_px: 707.9, fy_px: 707.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -57.3804969, lat_deg: -34.1995139, height_m: 6.5}
