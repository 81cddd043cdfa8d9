# Generated site 85 (seed 0): basin harbour, coast facing 76 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-085
description: 'Generated site 85 (seed 0): basin harbour, coast facing 76 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -143.8865716, lat_deg: 56.2393631}
land_file: gen-s0-085_land.geojson
domain: {lon_min_deg: -143.9052841, lat_min_deg: 56.230785, lon_max_deg: -143.8678507, lat_max_deg: 56.2479383}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 323.3
    points:
    - [-143.8911413, 56.2421374]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -143.8938647, lat_deg: 56.2376438, height_m: 22.0, yaw_deg: 65.4, pitch_deg: 6.1,
  fx_px: 1790.0, fy_px: 1790.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -143.8928029, lat_deg: 56.2366087, height_m: 33.1, yaw_deg: 62.2, pitch_deg: 2.9,
  fx_px: 715.1, fy_px: 715.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -143.8940857, lat_deg: 56.2381932, height_m: 22.9, yaw_deg: 54.2, pitch_deg: 1.2,
  fx_px: 2009.9, fy_px: 2009.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -143.890559, lat_deg: 56.2335359, height_m: 11.9, yaw_deg: 50.0, pitch_deg: 4.7,
  fx_px: 724.7, fy_px: 724.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -143.88911, lat_deg: 56.2444324, height_m: 5.8}
