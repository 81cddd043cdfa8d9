# Generated site 173 (seed 2): estuary harbour, coast facing 248 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-173
description: 'Generated site 173 (seed 2): estuary harbour, coast facing 248 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -165.8857054, lat_deg: 19.1960826}
land_file: gen-s2-173_land.geojson
domain: {lon_min_deg: -165.8965129, lat_min_deg: 19.1896507, lon_max_deg: -165.8748971, lat_max_deg: 19.2025138}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 149.6
    points:
    - [-165.8835747, 19.193685]
    - [-165.8417785, 19.2100018]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -165.8830956, lat_deg: 19.1973149, height_m: 8.7, yaw_deg: 256.8, pitch_deg: 3.6,
  fx_px: 1892.5, fy_px: 1892.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -165.882884, lat_deg: 19.1962804, height_m: 10.1, yaw_deg: 260.0, pitch_deg: 6.1,
  fx_px: 1793.1, fy_px: 1793.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -165.8823615, lat_deg: 19.1955946, height_m: 32.3, yaw_deg: 227.8, pitch_deg: 5.1,
  fx_px: 1656.3, fy_px: 1656.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -165.8836441, lat_deg: 19.1943919, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -165.8807539, lat_deg: 19.1956127, height_m: 4.7}
