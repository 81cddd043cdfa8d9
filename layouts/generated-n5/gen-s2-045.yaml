# Generated site 45 (seed 2): basin harbour, coast facing 293 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-045
description: 'Generated site 45 (seed 2): basin harbour, coast facing 293 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -112.1802336, lat_deg: -34.6650649}
land_file: gen-s2-045_land.geojson
domain: {lon_min_deg: -112.1941336, lat_min_deg: -34.6736622, lon_max_deg: -112.1663364, lat_max_deg: -34.656466}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 311.8
    points:
    - [-112.178476, -34.6614403]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -112.1774253, lat_deg: -34.6637241, height_m: 15.2, yaw_deg: 284.9, pitch_deg: 3.2,
  fx_px: 1493.5, fy_px: 1493.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -112.178165, lat_deg: -34.6664788, height_m: 31.2, yaw_deg: 293.1, pitch_deg: 5.0,
  fx_px: 1456.4, fy_px: 1456.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -112.1790124, lat_deg: -34.6679211, height_m: 14.1, yaw_deg: 285.5, pitch_deg: 4.1,
  fx_px: 1303.4, fy_px: 1303.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -112.1811899, lat_deg: -34.661642, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: -112.1813961, lat_deg: -34.6621434, height_m: 4.1}
