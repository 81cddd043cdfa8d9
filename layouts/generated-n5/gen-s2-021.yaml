# Generated site 21 (seed 2): basin harbour, coast facing 326 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-021
description: 'Generated site 21 (seed 2): basin harbour, coast facing 326 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 86.8309399, lat_deg: 45.9664627}
land_file: gen-s2-021_land.geojson
domain: {lon_min_deg: 86.8169565, lat_min_deg: 45.9593165, lon_max_deg: 86.8449269, lat_max_deg: 45.9736071}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 326.4
    points:
    - [86.8283273, 45.9627905]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 86.8297088, lat_deg: 45.9617119, height_m: 18.9, yaw_deg: 325.1, pitch_deg: 4.5,
  fx_px: 1346.5, fy_px: 1346.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 86.8286407, lat_deg: 45.961228, height_m: 9.3, yaw_deg: 309.9, pitch_deg: 1.0,
  fx_px: 508.3, fy_px: 508.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 86.8388591, lat_deg: 45.9662319, height_m: 32.6, yaw_deg: 299.0, pitch_deg: 5.3,
  fx_px: 706.4, fy_px: 706.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 86.8252216, lat_deg: 45.9634065, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: 86.8246347, lat_deg: 45.9630919, height_m: 4.4}
