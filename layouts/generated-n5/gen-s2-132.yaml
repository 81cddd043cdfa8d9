# Generated site 132 (seed 2): basin harbour, coast facing 124 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-132
description: 'Generated site 132 (seed 2): basin harbour, coast facing 124 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 59.8033073, lat_deg: -6.451249}
land_file: gen-s2-132_land.geojson
domain: {lon_min_deg: 59.7920062, lat_min_deg: -6.4576029, lon_max_deg: 59.8146082, lat_max_deg: -6.4448948}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 273.4
    points:
    - [59.8001694, -6.4506044]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 59.7971151, lat_deg: -6.4525618, height_m: 27.2, yaw_deg: 143.8, pitch_deg: 4.6,
  fx_px: 499.0, fy_px: 499.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 59.8010906, lat_deg: -6.4461944, height_m: 21.5, yaw_deg: 114.8, pitch_deg: 6.6,
  fx_px: 550.2, fy_px: 550.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 59.8007712, lat_deg: -6.446795, height_m: 15.2, yaw_deg: 157.1, pitch_deg: 7.7,
  fx_px: 726.9, fy_px: 726.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 59.802275, lat_deg: -6.4501952, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 59.8019993, lat_deg: -6.4506673, height_m: 7.7}
