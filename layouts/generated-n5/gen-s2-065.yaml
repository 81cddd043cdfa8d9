# Generated site 65 (seed 2): open harbour, coast facing 106 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-065
description: 'Generated site 65 (seed 2): open harbour, coast facing 106 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 89.8436531, lat_deg: 30.181998}
land_file: gen-s2-065_land.geojson
domain: {lon_min_deg: 89.832616, lat_min_deg: 30.1726563, lon_max_deg: 89.8546923, lat_max_deg: 30.1913388}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 253.8
    points:
    - [89.8420779, 30.1790802]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 89.8413279, lat_deg: 30.183256, height_m: 16.8, yaw_deg: 90.1, pitch_deg: 5.1,
  fx_px: 1671.5, fy_px: 1671.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 89.8395149, lat_deg: 30.1763991, height_m: 11.5, yaw_deg: 104.5, pitch_deg: 2.0,
  fx_px: 678.6, fy_px: 678.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 89.8407378, lat_deg: 30.1790267, height_m: 9.7, yaw_deg: 108.6, pitch_deg: 5.5,
  fx_px: 2060.3, fy_px: 2060.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 89.8411139, lat_deg: 30.1798839, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: 89.8430841, lat_deg: 30.1788291, height_m: 7.4}
