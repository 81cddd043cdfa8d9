# Generated site 188 (seed 0): estuary harbour, coast facing 248 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-188
description: 'Generated site 188 (seed 0): estuary harbour, coast facing 248 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 76.7097741, lat_deg: -48.7343255}
land_file: gen-s0-188_land.geojson
domain: {lon_min_deg: 76.6926349, lat_min_deg: -48.7431006, lon_max_deg: 76.7269074, lat_max_deg: -48.7255479}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 163.4
    points:
    - [76.7114193, -48.7315571]
    - [76.7794749, -48.713145]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 76.7208509, lat_deg: -48.7367162, height_m: 14.1, yaw_deg: 279.0, pitch_deg: 1.7,
  fx_px: 1396.6, fy_px: 1396.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 76.7208847, lat_deg: -48.7389712, height_m: 10.5, yaw_deg: 218.3, pitch_deg: 4.3,
  fx_px: 1301.8, fy_px: 1301.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 76.7150897, lat_deg: -48.72774, height_m: 28.9, yaw_deg: 244.2, pitch_deg: 2.0,
  fx_px: 2561.3, fy_px: 2561.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 76.7190967, lat_deg: -48.7346821, height_m: 13.0, yaw_deg: 253.7, pitch_deg: 1.7,
  fx_px: 1923.8, fy_px: 1923.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 76.7198892, lat_deg: -48.7352982, height_m: 9.3, yaw_deg: 252.0, pitch_deg: 6.2,
  fx_px: 1362.0, fy_px: 1362.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 76.7112539, lat_deg: -48.730742, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 76.7174273, lat_deg: -48.7289776, height_m: 4.5}
