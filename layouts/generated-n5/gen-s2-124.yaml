# Generated site 124 (seed 2): basin harbour, coast facing 57 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-124
description: 'Generated site 124 (seed 2): basin harbour, coast facing 57 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 70.4560298, lat_deg: -43.3824472}
land_file: gen-s2-124_land.geojson
domain: {lon_min_deg: 70.4448204, lat_min_deg: -43.3919466, lon_max_deg: 70.4672356, lat_max_deg: -43.3729466}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 258.3
    points:
    - [70.4513984, -43.3805136]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 70.4517027, lat_deg: -43.3830663, height_m: 28.3, yaw_deg: 24.2, pitch_deg: 1.2,
  fx_px: 1729.7, fy_px: 1729.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 70.452082, lat_deg: -43.3842816, height_m: 13.7, yaw_deg: 67.0, pitch_deg: 3.9,
  fx_px: 548.2, fy_px: 548.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 70.4526121, lat_deg: -43.3850316, height_m: 8.2, yaw_deg: 65.9, pitch_deg: 3.3,
  fx_px: 672.1, fy_px: 672.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 70.4524067, lat_deg: -43.3786147, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 70.4529515, lat_deg: -43.3791663, height_m: 5.8}
