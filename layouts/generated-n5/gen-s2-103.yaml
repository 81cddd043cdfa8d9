# Generated site 103 (seed 2): open harbour, coast facing 294 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-103
description: 'Generated site 103 (seed 2): open harbour, coast facing 294 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -140.1689165, lat_deg: 5.4451795}
land_file: gen-s2-103_land.geojson
domain: {lon_min_deg: -140.1790143, lat_min_deg: 5.4363219, lon_max_deg: -140.1588184, lat_max_deg: 5.4540369}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 207.5
    points:
    - [-140.1630848, 5.4470546]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -140.164444, lat_deg: 5.4411745, height_m: 19.7, yaw_deg: 264.6, pitch_deg: 1.0,
  fx_px: 2079.8, fy_px: 2079.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -140.1654452, lat_deg: 5.4392682, height_m: 14.0, yaw_deg: 310.3, pitch_deg: 2.2,
  fx_px: 722.1, fy_px: 722.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -140.1619124, lat_deg: 5.4486967, height_m: 10.0, yaw_deg: 276.8, pitch_deg: 1.3,
  fx_px: 460.3, fy_px: 460.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -140.1627487, lat_deg: 5.4463103, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -140.1635343, lat_deg: 5.4472556, height_m: 4.9}
