# Generated site 125 (seed 2): open harbour, coast facing 76 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-125
description: 'Generated site 125 (seed 2): open harbour, coast facing 76 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -91.887571, lat_deg: -42.8532422}
land_file: gen-s2-125_land.geojson
domain: {lon_min_deg: -91.9000378, lat_min_deg: -42.8631014, lon_max_deg: -91.8751081, lat_max_deg: -42.8433816}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 265.8
    points:
    - [-91.8907978, -42.8553259]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -91.891233, lat_deg: -42.8589485, height_m: 33.4, yaw_deg: 73.8, pitch_deg: 2.0,
  fx_px: 1726.0, fy_px: 1726.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -91.8948486, lat_deg: -42.8492578, height_m: 13.2, yaw_deg: 91.3, pitch_deg: 3.2,
  fx_px: 2023.5, fy_px: 2023.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -91.8924762, lat_deg: -42.8553541, height_m: 19.1, yaw_deg: 78.6, pitch_deg: 6.7,
  fx_px: 536.0, fy_px: 536.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -91.8894572, lat_deg: -42.8550861, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -91.8924663, lat_deg: -42.8550685, height_m: 6.2}
