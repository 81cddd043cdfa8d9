# Generated site 47 (seed 2): basin harbour, coast facing 195 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-047
description: 'Generated site 47 (seed 2): basin harbour, coast facing 195 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 125.5926281, lat_deg: -25.9583341}
land_file: gen-s2-047_land.geojson
domain: {lon_min_deg: 125.5806354, lat_min_deg: -25.9659869, lon_max_deg: 125.6046192, lat_max_deg: -25.9506804}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 282.4
    points:
    - [125.5946423, -25.9570924]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 125.5886833, lat_deg: -25.9538691, height_m: 28.6, yaw_deg: 174.6, pitch_deg: 3.0,
  fx_px: 1506.1, fy_px: 1506.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 125.5956103, lat_deg: -25.9555861, height_m: 33.0, yaw_deg: 207.6, pitch_deg: 3.8,
  fx_px: 741.5, fy_px: 741.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 125.5878844, lat_deg: -25.9540886, height_m: 22.0, yaw_deg: 208.6, pitch_deg: 5.6,
  fx_px: 1755.9, fy_px: 1755.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 125.5953205, lat_deg: -25.9588399, height_m: 8.0}
- {type: lidar, name: lidar_2, lon_deg: 125.5959553, lat_deg: -25.9589585, height_m: 4.4}
