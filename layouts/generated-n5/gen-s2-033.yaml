# Generated site 33 (seed 2): basin harbour, coast facing 291 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-033
description: 'Generated site 33 (seed 2): basin harbour, coast facing 291 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -25.6156905, lat_deg: 42.1370961}
land_file: gen-s2-033_land.geojson
domain: {lon_min_deg: -25.6296627, lat_min_deg: 42.1277858, lon_max_deg: -25.6017143, lat_max_deg: 42.1464048}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.5
    points:
    - [-25.614758, 42.1396254]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -25.6142047, lat_deg: 42.1351726, height_m: 20.5, yaw_deg: 289.8, pitch_deg: 5.2,
  fx_px: 1311.6, fy_px: 1311.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -25.6169425, lat_deg: 42.1303048, height_m: 13.0, yaw_deg: 298.1, pitch_deg: 7.9,
  fx_px: 1168.2, fy_px: 1168.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -25.6101413, lat_deg: 42.1425339, height_m: 16.1, yaw_deg: 262.1, pitch_deg: 2.8,
  fx_px: 724.3, fy_px: 724.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -25.6177843, lat_deg: 42.1389069, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -25.6175828, lat_deg: 42.1394038, height_m: 4.5}
