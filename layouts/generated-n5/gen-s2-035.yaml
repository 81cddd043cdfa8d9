# Generated site 35 (seed 2): open harbour, coast facing 39 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-035
description: 'Generated site 35 (seed 2): open harbour, coast facing 39 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -66.1108277, lat_deg: 59.4165099}
land_file: gen-s2-035_land.geojson
domain: {lon_min_deg: -66.1282267, lat_min_deg: 59.4072518, lon_max_deg: -66.0934191, lat_max_deg: 59.4257657}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 224.3
    points:
    - [-66.1192618, 59.4147068]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -66.1223513, lat_deg: 59.4151666, height_m: 27.4, yaw_deg: 33.5, pitch_deg: 5.4,
  fx_px: 627.7, fy_px: 627.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -66.1042765, lat_deg: 59.4080633, height_m: 14.9, yaw_deg: 10.9, pitch_deg: 3.5,
  fx_px: 678.0, fy_px: 678.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -66.1263011, lat_deg: 59.4166051, height_m: 33.0, yaw_deg: 17.6, pitch_deg: 5.9,
  fx_px: 2323.5, fy_px: 2323.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -66.1184779, lat_deg: 59.415207, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: -66.1210142, lat_deg: 59.4144516, height_m: 7.2}
