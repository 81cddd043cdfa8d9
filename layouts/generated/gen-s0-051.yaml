# Generated site 51 (seed 0): open harbour, coast facing 106 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-051
description: 'Generated site 51 (seed 0): open harbour, coast facing 106 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 123.3915391, lat_deg: -5.5391295}
land_file: gen-s0-051_land.geojson
domain: {lon_min_deg: 123.3830717, lat_min_deg: -5.5481896, lon_max_deg: 123.4000062, lat_max_deg: -5.5300694}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 225.2
    points:
    - [123.3879383, -5.5395575]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 123.3865693, lat_deg: -5.5423701, height_m: 14.9, yaw_deg: 85.2, pitch_deg: 5.0,
  fx_px: 1530.0, fy_px: 1530.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 123.3891008, lat_deg: -5.5320062, height_m: 14.4, yaw_deg: 75.7, pitch_deg: 2.8,
  fx_px: 2238.7, fy_px: 2238.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 123.3864883, lat_deg: -5.5430278, height_m: 30.8, yaw_deg: 105.6, pitch_deg: 4.2,
  fx_px: 530.4, fy_px: 530.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 123.3864668, lat_deg: -5.5416406, height_m: 26.3, yaw_deg: 131.2, pitch_deg: 3.5,
  fx_px: 687.4, fy_px: 687.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 123.388564, lat_deg: -5.5397394, height_m: 4.9}
