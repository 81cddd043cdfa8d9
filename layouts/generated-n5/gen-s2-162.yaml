# Generated site 162 (seed 2): basin harbour, coast facing 219 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-162
description: 'Generated site 162 (seed 2): basin harbour, coast facing 219 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -162.5319919, lat_deg: 17.6367063}
land_file: gen-s2-162_land.geojson
domain: {lon_min_deg: -162.5430753, lat_min_deg: 17.6274226, lon_max_deg: -162.5209074, lat_max_deg: 17.6459894}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 279.1
    points:
    - [-162.5302837, 17.6357638]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -162.5245659, lat_deg: 17.6342759, height_m: 24.6, yaw_deg: 215.3, pitch_deg: 4.6,
  fx_px: 1799.2, fy_px: 1799.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -162.5266199, lat_deg: 17.6353944, height_m: 8.5, yaw_deg: 241.3, pitch_deg: 3.2,
  fx_px: 1217.2, fy_px: 1217.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -162.5354827, lat_deg: 17.6421497, height_m: 21.9, yaw_deg: 190.6, pitch_deg: 4.7,
  fx_px: 2507.7, fy_px: 2507.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -162.5310864, lat_deg: 17.6338845, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -162.5305836, lat_deg: 17.6335349, height_m: 6.7}
