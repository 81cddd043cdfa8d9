# Generated site 114 (seed 0): open harbour, coast facing 297 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-114
description: 'Generated site 114 (seed 0): open harbour, coast facing 297 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 32.3528286, lat_deg: -29.523093}
land_file: gen-s0-114_land.geojson
domain: {lon_min_deg: 32.3402795, lat_min_deg: -29.529741, lon_max_deg: 32.3653762, lat_max_deg: -29.5164437}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 209.9
    points:
    - [32.3542822, -29.5234226]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 32.3527547, lat_deg: -29.5292264, height_m: 17.9, yaw_deg: 262.5, pitch_deg: 3.9,
  fx_px: 2518.2, fy_px: 2518.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 32.3547139, lat_deg: -29.5245362, height_m: 17.4, yaw_deg: 291.7, pitch_deg: 7.3,
  fx_px: 1221.8, fy_px: 1221.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 32.3579829, lat_deg: -29.5202446, height_m: 11.7, yaw_deg: 289.8, pitch_deg: 5.8,
  fx_px: 1341.0, fy_px: 1341.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 32.3553607, lat_deg: -29.5228271, height_m: 26.3, yaw_deg: 318.4, pitch_deg: 7.8,
  fx_px: 1442.5, fy_px: 1442.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 32.356919, lat_deg: -29.5212613, height_m: 14.6, yaw_deg: 306.5, pitch_deg: 4.0,
  fx_px: 1612.9, fy_px: 1612.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 32.3537592, lat_deg: -29.5231891, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: 32.3546431, lat_deg: -29.5241915, height_m: 6.0}
