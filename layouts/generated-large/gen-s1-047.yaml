# Generated site 47 (seed 1): open harbour, coast facing 307 deg, 4 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-047
description: 'Generated site 47 (seed 1): open harbour, coast facing 307 deg, 4 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -172.3850536, lat_deg: 6.5500329}
land_file: gen-s1-047_land.geojson
domain: {lon_min_deg: -172.3934394, lat_min_deg: 6.543356, lon_max_deg: -172.3766674, lat_max_deg: 6.5567096}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 270.5
    points:
    - [-172.3859199, 6.5482058]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -172.3851161, lat_deg: 6.5474169, height_m: 11.7, yaw_deg: 311.4, pitch_deg: 1.4,
  fx_px: 2043.4, fy_px: 2043.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -172.385138, lat_deg: 6.5475756, height_m: 10.3, yaw_deg: 320.5, pitch_deg: 1.0,
  fx_px: 1850.1, fy_px: 1850.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -172.3798603, lat_deg: 6.5526059, height_m: 11.8, yaw_deg: 287.5, pitch_deg: 5.2,
  fx_px: 1387.9, fy_px: 1387.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -172.3821682, lat_deg: 6.5499702, height_m: 17.6, yaw_deg: 332.5, pitch_deg: 2.7,
  fx_px: 675.3, fy_px: 675.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -172.3867632, lat_deg: 6.5488523, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -172.3866127, lat_deg: 6.5486777, height_m: 6.4}
- {type: lidar, name: lidar_3, lon_deg: -172.3853135, lat_deg: 6.5470572, height_m: 5.4}
