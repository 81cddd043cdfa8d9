# Generated site 122 (seed 0): open harbour, coast facing 211 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-122
description: 'Generated site 122 (seed 0): open harbour, coast facing 211 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 158.396382, lat_deg: -59.9970364}
land_file: gen-s0-122_land.geojson
domain: {lon_min_deg: 158.3754357, lat_min_deg: -60.0040874, lon_max_deg: 158.4173194, lat_max_deg: -59.989982}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 222.2
    points:
    - [158.4001413, -59.9969536]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 158.3993439, lat_deg: -59.995798, height_m: 21.1, yaw_deg: 187.8, pitch_deg: 6.3,
  fx_px: 672.0, fy_px: 672.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 158.3949794, lat_deg: -59.9937834, height_m: 12.6, yaw_deg: 209.9, pitch_deg: 3.1,
  fx_px: 494.1, fy_px: 494.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 158.3946466, lat_deg: -59.9938056, height_m: 16.3, yaw_deg: 195.7, pitch_deg: 8.0,
  fx_px: 492.8, fy_px: 492.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 158.4080574, lat_deg: -59.9978856, height_m: 23.8, yaw_deg: 190.0, pitch_deg: 5.6,
  fx_px: 1605.7, fy_px: 1605.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 158.3883226, lat_deg: -59.9922254, height_m: 23.3, yaw_deg: 180.7, pitch_deg: 5.9,
  fx_px: 568.1, fy_px: 568.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 158.3948568, lat_deg: -59.9938954, height_m: 25.5, yaw_deg: 208.2, pitch_deg: 4.1,
  fx_px: 1473.4, fy_px: 1473.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 158.4018183, lat_deg: -59.9965947, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 158.3995073, lat_deg: -59.9974875, height_m: 5.3}
