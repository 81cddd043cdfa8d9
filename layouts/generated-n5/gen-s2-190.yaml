# Generated site 190 (seed 2): estuary harbour, coast facing 135 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-190
description: 'Generated site 190 (seed 2): estuary harbour, coast facing 135 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -162.1695829, lat_deg: -26.2124913}
land_file: gen-s2-190_land.geojson
domain: {lon_min_deg: -162.182167, lat_min_deg: -26.221727, lon_max_deg: -162.1570008, lat_max_deg: -26.2032544}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 170.1
    points:
    - [-162.1728425, -26.2127007]
    - [-162.2097392, -26.1791082]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -162.1776899, lat_deg: -26.2137872, height_m: 8.9, yaw_deg: 131.4, pitch_deg: 1.9,
  fx_px: 1724.9, fy_px: 1724.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -162.1668133, lat_deg: -26.2052633, height_m: 22.6, yaw_deg: 139.0, pitch_deg: 4.6,
  fx_px: 633.6, fy_px: 633.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -162.1784568, lat_deg: -26.2148379, height_m: 33.4, yaw_deg: 137.5, pitch_deg: 4.9,
  fx_px: 1545.5, fy_px: 1545.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -162.1761209, lat_deg: -26.2110647, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -162.1737009, lat_deg: -26.2131758, height_m: 7.5}
