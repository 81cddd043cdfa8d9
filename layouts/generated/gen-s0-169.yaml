# Generated site 169 (seed 0): open harbour, coast facing 12 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-169
description: 'Generated site 169 (seed 0): open harbour, coast facing 12 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 125.283354, lat_deg: -48.2981742}
land_file: gen-s0-169_land.geojson
domain: {lon_min_deg: 125.2700111, lat_min_deg: -48.3052482, lon_max_deg: 125.2966932, lat_max_deg: -48.2910986}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 231.0
    points:
    - [125.2871087, -48.30008]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 125.2749608, lat_deg: -48.2990327, height_m: 27.1, yaw_deg: 12.7, pitch_deg: 6.4,
  fx_px: 1356.6, fy_px: 1356.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 125.2826048, lat_deg: -48.2998612, height_m: 18.7, yaw_deg: 353.1, pitch_deg: 4.3,
  fx_px: 479.8, fy_px: 479.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 125.2798804, lat_deg: -48.2999803, height_m: 27.2, yaw_deg: 25.2, pitch_deg: 2.5,
  fx_px: 2570.6, fy_px: 2570.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 125.2898216, lat_deg: -48.3012449, height_m: 28.6, yaw_deg: 342.3, pitch_deg: 1.2,
  fx_px: 2166.3, fy_px: 2166.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 125.2829784, lat_deg: -48.2999346, height_m: 30.3, yaw_deg: 33.6, pitch_deg: 2.4,
  fx_px: 602.0, fy_px: 602.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 125.2875024, lat_deg: -48.3011622, height_m: 22.7, yaw_deg: 347.7, pitch_deg: 5.6,
  fx_px: 718.9, fy_px: 718.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 125.2860656, lat_deg: -48.3007705, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 125.2873243, lat_deg: -48.2993933, height_m: 5.0}
