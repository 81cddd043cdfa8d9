# Generated site 63 (seed 2): estuary harbour, coast facing 156 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-063
description: 'Generated site 63 (seed 2): estuary harbour, coast facing 156 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -115.7808838, lat_deg: -20.1646314}
land_file: gen-s2-063_land.geojson
domain: {lon_min_deg: -115.7896382, lat_min_deg: -20.1724388, lon_max_deg: -115.7721304, lat_max_deg: -20.1568235}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 193.9
    points:
    - [-115.7787929, -20.1618021]
    - [-115.7937235, -20.1301909]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -115.7829647, lat_deg: -20.1611635, height_m: 33.4, yaw_deg: 137.3, pitch_deg: 4.7,
  fx_px: 1199.8, fy_px: 1199.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -115.7861507, lat_deg: -20.1623482, height_m: 18.6, yaw_deg: 187.8, pitch_deg: 3.8,
  fx_px: 607.3, fy_px: 607.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -115.7824271, lat_deg: -20.1609079, height_m: 9.5, yaw_deg: 162.2, pitch_deg: 7.3,
  fx_px: 536.1, fy_px: 536.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -115.7811714, lat_deg: -20.1596244, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: -115.7778319, lat_deg: -20.1611698, height_m: 5.3}
