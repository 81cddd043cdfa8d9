# Generated site 26 (seed 0): basin harbour, coast facing 278 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-026
description: 'Generated site 26 (seed 0): basin harbour, coast facing 278 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 122.5467831, lat_deg: 31.5757399}
land_file: gen-s0-026_land.geojson
domain: {lon_min_deg: 122.5352061, lat_min_deg: 31.5661851, lon_max_deg: 122.5583625, lat_max_deg: 31.5852937}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 281.3
    points:
    - [122.5474776, 31.5798892]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 122.5466249, lat_deg: 31.5685427, height_m: 32.1, yaw_deg: 287.0, pitch_deg: 1.1,
  fx_px: 451.2, fy_px: 451.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 122.54903, lat_deg: 31.5785683, height_m: 21.5, yaw_deg: 262.1, pitch_deg: 1.3,
  fx_px: 1634.1, fy_px: 1634.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 122.548577, lat_deg: 31.5738021, height_m: 10.3, yaw_deg: 300.5, pitch_deg: 5.0,
  fx_px: 548.9, fy_px: 548.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 122.5478872, lat_deg: 31.5724855, height_m: 20.6, yaw_deg: 265.2, pitch_deg: 7.9,
  fx_px: 2584.1, fy_px: 2584.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 122.5491704, lat_deg: 31.578649, height_m: 9.0, yaw_deg: 308.9, pitch_deg: 7.0,
  fx_px: 678.0, fy_px: 678.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 122.5488284, lat_deg: 31.5765395, height_m: 14.5, yaw_deg: 289.8, pitch_deg: 4.3,
  fx_px: 1401.0, fy_px: 1401.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 122.5487559, lat_deg: 31.5741819, height_m: 24.7, yaw_deg: 310.0, pitch_deg: 5.8,
  fx_px: 1679.2, fy_px: 1679.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 122.545389, lat_deg: 31.5785825, height_m: 5.6}
