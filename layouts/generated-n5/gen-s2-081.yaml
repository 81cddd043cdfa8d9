# Generated site 81 (seed 2): open harbour, coast facing 270 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-081
description: 'Generated site 81 (seed 2): open harbour, coast facing 270 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -88.6274903, lat_deg: -57.5241345}
land_file: gen-s2-081_land.geojson
domain: {lon_min_deg: -88.6479748, lat_min_deg: -57.5306136, lon_max_deg: -88.6070131, lat_max_deg: -57.5176521}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 218.7
    points:
    - [-88.6229102, -57.5244533]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -88.6214534, lat_deg: -57.5274366, height_m: 14.6, yaw_deg: 270.9, pitch_deg: 3.9,
  fx_px: 1636.1, fy_px: 1636.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -88.6214718, lat_deg: -57.5240573, height_m: 12.1, yaw_deg: 239.4, pitch_deg: 2.3,
  fx_px: 1145.6, fy_px: 1145.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -88.6218819, lat_deg: -57.5282186, height_m: 18.8, yaw_deg: 253.3, pitch_deg: 3.4,
  fx_px: 737.3, fy_px: 737.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -88.6216031, lat_deg: -57.5249971, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -88.6240075, lat_deg: -57.524449, height_m: 7.1}
