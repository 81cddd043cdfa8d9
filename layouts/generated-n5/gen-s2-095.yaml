# Generated site 95 (seed 2): open harbour, coast facing 356 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-095
description: 'Generated site 95 (seed 2): open harbour, coast facing 356 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -78.7247736, lat_deg: -54.4012059}
land_file: gen-s2-095_land.geojson
domain: {lon_min_deg: -78.7408068, lat_min_deg: -54.4080751, lon_max_deg: -78.7087457, lat_max_deg: -54.3943346}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 262.7
    points:
    - [-78.7298012, -54.4018154]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -78.7243101, lat_deg: -54.4024688, height_m: 17.5, yaw_deg: 29.2, pitch_deg: 3.6,
  fx_px: 1375.1, fy_px: 1375.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -78.7283818, lat_deg: -54.4027137, height_m: 18.0, yaw_deg: 332.7, pitch_deg: 3.1,
  fx_px: 1148.4, fy_px: 1148.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -78.731142, lat_deg: -54.4031541, height_m: 13.1, yaw_deg: 336.2, pitch_deg: 6.2,
  fx_px: 696.0, fy_px: 696.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -78.7306033, lat_deg: -54.4029496, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -78.7299084, lat_deg: -54.400832, height_m: 4.1}
