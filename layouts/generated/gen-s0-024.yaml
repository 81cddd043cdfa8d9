# Generated site 24 (seed 0): open harbour, coast facing 293 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-024
description: 'Generated site 24 (seed 0): open harbour, coast facing 293 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -125.0584728, lat_deg: -12.5681958}
land_file: gen-s0-024_land.geojson
domain: {lon_min_deg: -125.0672125, lat_min_deg: -12.5780344, lon_max_deg: -125.0497337, lat_max_deg: -12.5583569}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 240.4
    points:
    - [-125.0554112, -12.5686446]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -125.0536393, lat_deg: -12.5677668, height_m: 9.1, yaw_deg: 318.1, pitch_deg: 6.2,
  fx_px: 1993.4, fy_px: 1993.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -125.0533809, lat_deg: -12.5662861, height_m: 30.5, yaw_deg: 285.6, pitch_deg: 1.2,
  fx_px: 1254.0, fy_px: 1254.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -125.0550044, lat_deg: -12.5706597, height_m: 32.6, yaw_deg: 275.7, pitch_deg: 1.9,
  fx_px: 1593.2, fy_px: 1593.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -125.0557879, lat_deg: -12.5737961, height_m: 34.8, yaw_deg: 324.8, pitch_deg: 1.1,
  fx_px: 1271.9, fy_px: 1271.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -125.0553861, lat_deg: -12.5712118, height_m: 5.6}
