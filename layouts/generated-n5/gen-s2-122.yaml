# Generated site 122 (seed 2): basin harbour, coast facing 106 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-122
description: 'Generated site 122 (seed 2): basin harbour, coast facing 106 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -24.2539802, lat_deg: -34.4656092}
land_file: gen-s2-122_land.geojson
domain: {lon_min_deg: -24.2641328, lat_min_deg: -34.4746523, lon_max_deg: -24.2438298, lat_max_deg: -34.4565652}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 271.0
    points:
    - [-24.2582728, -34.4678708]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -24.2569105, lat_deg: -34.4613319, height_m: 16.4, yaw_deg: 122.5, pitch_deg: 1.7,
  fx_px: 476.8, fy_px: 476.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -24.2579852, lat_deg: -34.4651629, height_m: 16.6, yaw_deg: 82.6, pitch_deg: 2.9,
  fx_px: 1207.7, fy_px: 1207.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -24.2577102, lat_deg: -34.4645757, height_m: 34.8, yaw_deg: 129.4, pitch_deg: 4.0,
  fx_px: 2217.0, fy_px: 2217.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -24.2564021, lat_deg: -34.4674065, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: -24.2561947, lat_deg: -34.4666842, height_m: 6.5}
