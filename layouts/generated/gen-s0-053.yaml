# Generated site 53 (seed 0): basin harbour, coast facing 131 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-053
description: 'Generated site 53 (seed 0): basin harbour, coast facing 131 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -104.7369066, lat_deg: 49.025549}
land_file: gen-s0-053_land.geojson
domain: {lon_min_deg: -104.7528619, lat_min_deg: 49.0175078, lon_max_deg: -104.7209461, lat_max_deg: 49.033588}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.0
    points:
    - [-104.7378885, 49.0293664]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -104.7466867, lat_deg: 49.0263064, height_m: 19.7, yaw_deg: 122.7, pitch_deg: 5.3,
  fx_px: 1444.6, fy_px: 1444.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -104.7382139, lat_deg: 49.0318819, height_m: 33.6, yaw_deg: 163.7, pitch_deg: 5.4,
  fx_px: 1746.5, fy_px: 1746.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -104.7344221, lat_deg: 49.0297178, height_m: 7.0}
