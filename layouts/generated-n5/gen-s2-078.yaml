# Generated site 78 (seed 2): basin harbour, coast facing 104 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-078
description: 'Generated site 78 (seed 2): basin harbour, coast facing 104 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 103.0722016, lat_deg: -35.570528}
land_file: gen-s2-078_land.geojson
domain: {lon_min_deg: 103.0580434, lat_min_deg: -35.5798134, lon_max_deg: 103.0863565, lat_max_deg: -35.5612408}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 252.4
    points:
    - [103.0683124, -35.5694584]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 103.0658132, lat_deg: -35.5755751, height_m: 13.4, yaw_deg: 117.1, pitch_deg: 6.8,
  fx_px: 603.0, fy_px: 603.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 103.0664359, lat_deg: -35.5740646, height_m: 26.7, yaw_deg: 78.1, pitch_deg: 3.1,
  fx_px: 465.5, fy_px: 465.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 103.0669987, lat_deg: -35.5688126, height_m: 23.8, yaw_deg: 107.7, pitch_deg: 5.2,
  fx_px: 2163.3, fy_px: 2163.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 103.0700568, lat_deg: -35.5691568, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: 103.0702498, lat_deg: -35.5683518, height_m: 6.8}
