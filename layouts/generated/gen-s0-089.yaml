# Generated site 89 (seed 0): open harbour, coast facing 311 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-089
description: 'Generated site 89 (seed 0): open harbour, coast facing 311 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -28.7689756, lat_deg: 46.33528}
land_file: gen-s0-089_land.geojson
domain: {lon_min_deg: -28.7849226, lat_min_deg: 46.3254195, lon_max_deg: -28.7530229, lat_max_deg: 46.3451383}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 210.4
    points:
    - [-28.7617935, 46.333718]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -28.7664383, lat_deg: 46.3301314, height_m: 25.9, yaw_deg: 295.5, pitch_deg: 2.1,
  fx_px: 511.7, fy_px: 511.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -28.7591958, lat_deg: 46.3344422, height_m: 15.2, yaw_deg: 325.2, pitch_deg: 3.6,
  fx_px: 466.1, fy_px: 466.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -28.7666475, lat_deg: 46.3300693, height_m: 13.5, yaw_deg: 324.1, pitch_deg: 1.4,
  fx_px: 1172.6, fy_px: 1172.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -28.7695526, lat_deg: 46.3272932, height_m: 16.1, yaw_deg: 325.6, pitch_deg: 7.8,
  fx_px: 2258.2, fy_px: 2258.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -28.7680026, lat_deg: 46.3286719, height_m: 25.6, yaw_deg: 279.7, pitch_deg: 7.9,
  fx_px: 604.8, fy_px: 604.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -28.7616203, lat_deg: 46.3328944, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: -28.762354, lat_deg: 46.3340588, height_m: 4.2}
