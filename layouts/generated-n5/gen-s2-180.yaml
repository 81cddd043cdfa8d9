# Generated site 180 (seed 2): open harbour, coast facing 175 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-180
description: 'Generated site 180 (seed 2): open harbour, coast facing 175 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 171.4778819, lat_deg: -34.3789501}
land_file: gen-s2-180_land.geojson
domain: {lon_min_deg: 171.4671687, lat_min_deg: -34.3863327, lon_max_deg: 171.4885934, lat_max_deg: -34.3715666}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 253.2
    points:
    - [171.4808221, -34.3780694]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 171.4804156, lat_deg: -34.3769656, height_m: 11.4, yaw_deg: 175.1, pitch_deg: 2.4,
  fx_px: 1612.5, fy_px: 1612.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 171.4739029, lat_deg: -34.3772503, height_m: 19.0, yaw_deg: 173.8, pitch_deg: 5.9,
  fx_px: 2194.9, fy_px: 2194.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 171.4764221, lat_deg: -34.3771191, height_m: 26.8, yaw_deg: 201.9, pitch_deg: 7.7,
  fx_px: 2268.9, fy_px: 2268.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 171.4809152, lat_deg: -34.3789693, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: 171.4839854, lat_deg: -34.3768229, height_m: 6.5}
