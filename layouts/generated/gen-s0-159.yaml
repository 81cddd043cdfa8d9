# Generated site 159 (seed 0): basin harbour, coast facing 232 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-159
description: 'Generated site 159 (seed 0): basin harbour, coast facing 232 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 59.5532822, lat_deg: 32.5835041}
land_file: gen-s0-159_land.geojson
domain: {lon_min_deg: 59.5404159, lat_min_deg: 32.5755485, lon_max_deg: 59.5661508, lat_max_deg: 32.5914584}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 245.1
    points:
    - [59.5564888, 32.5824024]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 59.5576314, lat_deg: 32.583172, height_m: 18.2, yaw_deg: 202.0, pitch_deg: 4.7,
  fx_px: 1835.3, fy_px: 1835.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 59.552428, lat_deg: 32.5896708, height_m: 28.6, yaw_deg: 231.3, pitch_deg: 4.9,
  fx_px: 1687.1, fy_px: 1687.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 59.5577909, lat_deg: 32.5831398, height_m: 34.4, yaw_deg: 223.1, pitch_deg: 2.5,
  fx_px: 1271.2, fy_px: 1271.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 59.5555759, lat_deg: 32.5809634, height_m: 6.3}
