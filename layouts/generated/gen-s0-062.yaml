# Generated site 62 (seed 0): estuary harbour, coast facing 262 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-062
description: 'Generated site 62 (seed 0): estuary harbour, coast facing 262 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -145.9753703, lat_deg: -11.0834944}
land_file: gen-s0-062_land.geojson
domain: {lon_min_deg: -145.9842643, lat_min_deg: -11.0903781, lon_max_deg: -145.9664767, lat_max_deg: -11.0766104}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 195.8
    points:
    - [-145.9743522, -11.080247]
    - [-145.9373944, -11.0750777]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -145.9714257, lat_deg: -11.0876364, height_m: 30.6, yaw_deg: 295.9, pitch_deg: 5.0,
  fx_px: 578.3, fy_px: 578.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -145.9724997, lat_deg: -11.0824629, height_m: 15.0, yaw_deg: 233.4, pitch_deg: 7.7,
  fx_px: 513.5, fy_px: 513.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -145.9718377, lat_deg: -11.0845395, height_m: 22.9, yaw_deg: 251.2, pitch_deg: 4.0,
  fx_px: 2109.5, fy_px: 2109.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -145.9712176, lat_deg: -11.0869667, height_m: 28.3, yaw_deg: 231.2, pitch_deg: 4.5,
  fx_px: 1346.4, fy_px: 1346.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -145.9713494, lat_deg: -11.0863002, height_m: 28.8, yaw_deg: 239.4, pitch_deg: 5.1,
  fx_px: 676.6, fy_px: 676.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -145.9725413, lat_deg: -11.0824115, height_m: 8.6, yaw_deg: 238.6, pitch_deg: 2.9,
  fx_px: 1833.9, fy_px: 1833.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -145.972328, lat_deg: -11.08285, height_m: 18.7, yaw_deg: 258.7, pitch_deg: 2.7,
  fx_px: 496.3, fy_px: 496.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -145.9714259, lat_deg: -11.0786435, height_m: 7.5}
