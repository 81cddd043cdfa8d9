# Generated site 136 (seed 0): open harbour, coast facing 32 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-136
description: 'Generated site 136 (seed 0): open harbour, coast facing 32 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -56.984502, lat_deg: -27.4043082}
land_file: gen-s0-136_land.geojson
domain: {lon_min_deg: -56.9962555, lat_min_deg: -27.4124015, lon_max_deg: -56.9727501, lat_max_deg: -27.3962138}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 214.2
    points:
    - [-56.988158, -27.4044426]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -56.9801053, lat_deg: -27.4096894, height_m: 11.1, yaw_deg: 53.0, pitch_deg: 7.1,
  fx_px: 1452.2, fy_px: 1452.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -56.9889591, lat_deg: -27.4048675, height_m: 10.0, yaw_deg: 38.0, pitch_deg: 1.6,
  fx_px: 734.0, fy_px: 734.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -56.9919549, lat_deg: -27.4030897, height_m: 25.8, yaw_deg: 15.8, pitch_deg: 6.6,
  fx_px: 700.9, fy_px: 700.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -56.9907346, lat_deg: -27.4038363, height_m: 5.5}
