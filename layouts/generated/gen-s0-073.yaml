# Generated site 73 (seed 0): open harbour, coast facing 345 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-073
description: 'Generated site 73 (seed 0): open harbour, coast facing 345 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -67.6240628, lat_deg: -18.2594844}
land_file: gen-s0-073_land.geojson
domain: {lon_min_deg: -67.6363191, lat_min_deg: -18.2676532, lon_max_deg: -67.6118076, lat_max_deg: -18.2513148}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 230.2
    points:
    - [-67.6239903, -18.2627199]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -67.6238109, lat_deg: -18.2635663, height_m: 30.0, yaw_deg: 317.5, pitch_deg: 5.2,
  fx_px: 1338.3, fy_px: 1338.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -67.6170361, lat_deg: -18.2621347, height_m: 22.5, yaw_deg: 11.5, pitch_deg: 5.6,
  fx_px: 684.0, fy_px: 684.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -67.6255313, lat_deg: -18.2641881, height_m: 18.1, yaw_deg: 317.7, pitch_deg: 6.1,
  fx_px: 2126.2, fy_px: 2126.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -67.6252703, lat_deg: -18.263999, height_m: 5.1}
