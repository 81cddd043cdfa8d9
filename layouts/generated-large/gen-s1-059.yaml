# Generated site 59 (seed 1): basin harbour, coast facing 240 deg, 6 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-059
description: 'Generated site 59 (seed 1): basin harbour, coast facing 240 deg, 6 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -47.2922458, lat_deg: -37.1440463}
land_file: gen-s1-059_land.geojson
domain: {lon_min_deg: -47.3065049, lat_min_deg: -37.1520187, lon_max_deg: -47.2779896, lat_max_deg: -37.1360721}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 255.8
    points:
    - [-47.2889821, -37.1450366]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -47.2865486, lat_deg: -37.1451577, height_m: 30.0, yaw_deg: 247.4, pitch_deg: 7.9,
  fx_px: 2625.6, fy_px: 2625.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -47.2864859, lat_deg: -37.1450779, height_m: 29.8, yaw_deg: 255.0, pitch_deg: 8.0,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -47.2910367, lat_deg: -37.1394597, height_m: 31.4, yaw_deg: 216.9, pitch_deg: 1.5,
  fx_px: 2007.9, fy_px: 2007.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -47.2925392, lat_deg: -37.1373081, height_m: 29.3, yaw_deg: 267.3, pitch_deg: 4.1,
  fx_px: 2163.5, fy_px: 2163.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -47.2880005, lat_deg: -37.1440675, height_m: 18.8, yaw_deg: 209.6, pitch_deg: 5.7,
  fx_px: 1967.7, fy_px: 1967.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -47.2925055, lat_deg: -37.1372104, height_m: 16.7, yaw_deg: 222.9, pitch_deg: 1.5,
  fx_px: 456.4, fy_px: 456.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -47.2903937, lat_deg: -37.146253, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -47.2898727, lat_deg: -37.1469089, height_m: 6.4}
- {type: lidar, name: lidar_3, lon_deg: -47.2894417, lat_deg: -37.1467754, height_m: 5.7}
