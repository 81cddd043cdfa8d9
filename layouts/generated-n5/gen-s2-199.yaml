# Generated site 199 (seed 2): basin harbour, coast facing 65 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-199
description: 'Generated site 199 (seed 2): basin harbour, coast facing 65 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -23.5202381, lat_deg: 52.5371291}
land_file: gen-s2-199_land.geojson
domain: {lon_min_deg: -23.538878, lat_min_deg: 52.5302657, lon_max_deg: -23.5015924, lat_max_deg: 52.5439895}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 317.2
    points:
    - [-23.5211849, 52.5366851]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -23.5224332, lat_deg: 52.5353019, height_m: 23.8, yaw_deg: 91.7, pitch_deg: 6.7,
  fx_px: 2543.1, fy_px: 2543.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -23.5211996, lat_deg: 52.5337556, height_m: 33.2, yaw_deg: 96.3, pitch_deg: 1.2,
  fx_px: 1826.1, fy_px: 1826.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -23.5276972, lat_deg: 52.5407182, height_m: 20.9, yaw_deg: 40.8, pitch_deg: 2.1,
  fx_px: 1506.3, fy_px: 1506.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -23.5201276, lat_deg: 52.5387979, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -23.5204514, lat_deg: 52.53913, height_m: 4.9}
