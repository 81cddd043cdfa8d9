# Generated site 186 (seed 2): basin harbour, coast facing 349 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-186
description: 'Generated site 186 (seed 2): basin harbour, coast facing 349 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 150.5901573, lat_deg: 56.4966329}
land_file: gen-s2-186_land.geojson
domain: {lon_min_deg: 150.5703629, lat_min_deg: 56.4882347, lon_max_deg: 150.6099604, lat_max_deg: 56.505028}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 281.7
    points:
    - [150.597383, 56.4958011]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 150.5843129, lat_deg: 56.4926006, height_m: 15.2, yaw_deg: 347.7, pitch_deg: 2.5,
  fx_px: 575.6, fy_px: 575.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 150.5804083, lat_deg: 56.4922131, height_m: 14.5, yaw_deg: 5.4, pitch_deg: 1.9,
  fx_px: 1414.7, fy_px: 1414.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 150.5923554, lat_deg: 56.4936071, height_m: 28.6, yaw_deg: 322.2, pitch_deg: 4.8,
  fx_px: 1219.5, fy_px: 1219.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 150.5954662, lat_deg: 56.4976335, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: 150.5947161, lat_deg: 56.4975188, height_m: 4.4}
