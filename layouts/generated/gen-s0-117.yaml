# Generated site 117 (seed 0): basin harbour, coast facing 277 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-117
description: 'Generated site 117 (seed 0): basin harbour, coast facing 277 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 159.1795046, lat_deg: 41.6395334}
land_file: gen-s0-117_land.geojson
domain: {lon_min_deg: 159.1663053, lat_min_deg: 41.6329433, lon_max_deg: 159.1927066, lat_max_deg: 41.646122}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 299.0
    points:
    - [159.1818193, 41.6371986]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 159.1826888, lat_deg: 41.6348434, height_m: 29.4, yaw_deg: 291.5, pitch_deg: 1.0,
  fx_px: 678.7, fy_px: 678.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 159.1846229, lat_deg: 41.6402719, height_m: 34.2, yaw_deg: 284.8, pitch_deg: 5.9,
  fx_px: 641.3, fy_px: 641.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 159.1837425, lat_deg: 41.6361124, height_m: 12.2, yaw_deg: 257.7, pitch_deg: 7.7,
  fx_px: 579.3, fy_px: 579.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 159.1792345, lat_deg: 41.6365384, height_m: 5.5}
