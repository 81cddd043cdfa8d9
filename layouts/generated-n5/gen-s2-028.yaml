# Generated site 28 (seed 2): basin harbour, coast facing 12 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-028
description: 'Generated site 28 (seed 2): basin harbour, coast facing 12 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -152.4394237, lat_deg: 31.4254527}
land_file: gen-s2-028_land.geojson
domain: {lon_min_deg: -152.4514842, lat_min_deg: 31.4169332, lon_max_deg: -152.4273611, lat_max_deg: 31.433971}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 261.4
    points:
    - [-152.4404397, 31.423708]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -152.4458136, lat_deg: 31.4239067, height_m: 27.4, yaw_deg: 3.1, pitch_deg: 7.1,
  fx_px: 2035.7, fy_px: 2035.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -152.4331846, lat_deg: 31.4212357, height_m: 15.1, yaw_deg: 2.5, pitch_deg: 7.2,
  fx_px: 522.8, fy_px: 522.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -152.4422345, lat_deg: 31.4229602, height_m: 21.2, yaw_deg: 11.0, pitch_deg: 6.9,
  fx_px: 544.1, fy_px: 544.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -152.4418268, lat_deg: 31.4253351, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -152.4413244, lat_deg: 31.4252779, height_m: 5.7}
