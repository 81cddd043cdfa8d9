# Generated site 136 (seed 2): basin harbour, coast facing 295 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-136
description: 'Generated site 136 (seed 2): basin harbour, coast facing 295 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 108.9388423, lat_deg: 51.8083123}
land_file: gen-s2-136_land.geojson
domain: {lon_min_deg: 108.9239789, lat_min_deg: 51.7996997, lon_max_deg: 108.9537114, lat_max_deg: 51.8169231}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 271.3
    points:
    - [108.9425036, 51.8077076]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 108.94174, lat_deg: 51.8037999, height_m: 18.2, yaw_deg: 274.3, pitch_deg: 2.3,
  fx_px: 520.3, fy_px: 520.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 108.9464495, lat_deg: 51.8104276, height_m: 12.7, yaw_deg: 260.5, pitch_deg: 7.8,
  fx_px: 690.8, fy_px: 690.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 108.9419018, lat_deg: 51.8041831, height_m: 34.2, yaw_deg: 272.8, pitch_deg: 2.8,
  fx_px: 655.7, fy_px: 655.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 108.9391598, lat_deg: 51.807178, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 108.9395765, lat_deg: 51.8078255, height_m: 7.1}
