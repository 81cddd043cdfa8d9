# Generated site 79 (seed 2): open harbour, coast facing 315 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-079
description: 'Generated site 79 (seed 2): open harbour, coast facing 315 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -22.3491339, lat_deg: 5.7471989}
land_file: gen-s2-079_land.geojson
domain: {lon_min_deg: -22.3596076, lat_min_deg: 5.7404237, lon_max_deg: -22.3386599, lat_max_deg: 5.753974}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 259.6
    points:
    - [-22.3485377, 5.7444297]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -22.3488495, lat_deg: 5.7427245, height_m: 18.0, yaw_deg: 321.6, pitch_deg: 7.2,
  fx_px: 557.3, fy_px: 557.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -22.3416547, lat_deg: 5.7497326, height_m: 15.1, yaw_deg: 283.2, pitch_deg: 2.8,
  fx_px: 2181.7, fy_px: 2181.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -22.3432243, lat_deg: 5.7473125, height_m: 10.1, yaw_deg: 339.9, pitch_deg: 1.4,
  fx_px: 533.8, fy_px: 533.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -22.3481596, lat_deg: 5.7432807, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -22.3492168, lat_deg: 5.7451126, height_m: 7.2}
