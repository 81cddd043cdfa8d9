# Generated site 86 (seed 2): open harbour, coast facing 247 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-086
description: 'Generated site 86 (seed 2): open harbour, coast facing 247 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -176.7976623, lat_deg: 56.0837489}
land_file: gen-s2-086_land.geojson
domain: {lon_min_deg: -176.8157313, lat_min_deg: 56.0747389, lon_max_deg: -176.7795849, lat_max_deg: 56.0927563}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 272.6
    points:
    - [-176.7943221, 56.0831533]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -176.7905222, lat_deg: 56.0803136, height_m: 11.4, yaw_deg: 246.0, pitch_deg: 1.6,
  fx_px: 494.7, fy_px: 494.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -176.7913312, lat_deg: 56.0814766, height_m: 32.2, yaw_deg: 273.6, pitch_deg: 3.7,
  fx_px: 1265.6, fy_px: 1265.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -176.7975895, lat_deg: 56.0894859, height_m: 23.5, yaw_deg: 222.4, pitch_deg: 3.8,
  fx_px: 1683.7, fy_px: 1683.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -176.7919851, lat_deg: 56.0831124, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -176.7960966, lat_deg: 56.0827413, height_m: 6.3}
