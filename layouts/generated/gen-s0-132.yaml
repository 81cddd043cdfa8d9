# Generated site 132 (seed 0): open harbour, coast facing 102 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-132
description: 'Generated site 132 (seed 0): open harbour, coast facing 102 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -2.1763318, lat_deg: 3.7664117}
land_file: gen-s0-132_land.geojson
domain: {lon_min_deg: -2.1873104, lat_min_deg: 3.757873, lon_max_deg: -2.165353, lat_max_deg: 3.7749501}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 221.8
    points:
    - [-2.1772708, 3.7662914]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -2.1775975, lat_deg: 3.7675649, height_m: 15.4, yaw_deg: 112.8, pitch_deg: 4.2,
  fx_px: 715.9, fy_px: 715.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -2.1794305, lat_deg: 3.7605591, height_m: 14.4, yaw_deg: 115.4, pitch_deg: 7.2,
  fx_px: 2237.9, fy_px: 2237.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -2.1773909, lat_deg: 3.7704557, height_m: 20.6, yaw_deg: 69.4, pitch_deg: 1.7,
  fx_px: 1729.8, fy_px: 1729.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -2.1781361, lat_deg: 3.7651946, height_m: 27.9, yaw_deg: 113.8, pitch_deg: 1.2,
  fx_px: 2590.9, fy_px: 2590.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -2.17851, lat_deg: 3.7637202, height_m: 11.9, yaw_deg: 81.1, pitch_deg: 7.9,
  fx_px: 523.4, fy_px: 523.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -2.1778764, lat_deg: 3.7669782, height_m: 4.1}
