# Generated site 92 (seed 2): estuary harbour, coast facing 196 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-092
description: 'Generated site 92 (seed 2): estuary harbour, coast facing 196 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -147.4375178, lat_deg: -50.171742}
land_file: gen-s2-092_land.geojson
domain: {lon_min_deg: -147.4505856, lat_min_deg: -50.1793127, lon_max_deg: -147.4244541, lat_max_deg: -50.1641698}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 143.4
    points:
    - [-147.4435141, -50.1719133]
    - [-147.4283043, -50.1368975]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -147.43273, lat_deg: -50.1709326, height_m: 8.8, yaw_deg: 196.2, pitch_deg: 4.9,
  fx_px: 1181.5, fy_px: 1181.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -147.434579, lat_deg: -50.1707694, height_m: 22.5, yaw_deg: 181.1, pitch_deg: 5.2,
  fx_px: 487.7, fy_px: 487.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -147.4413074, lat_deg: -50.1694661, height_m: 34.7, yaw_deg: 209.8, pitch_deg: 5.7,
  fx_px: 1228.4, fy_px: 1228.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -147.4425029, lat_deg: -50.1718799, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -147.4443521, lat_deg: -50.1715484, height_m: 5.0}
