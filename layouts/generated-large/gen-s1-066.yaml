# Generated site 66 (seed 1): estuary harbour, coast facing 32 deg, 7 camera(s) and 4 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-066
description: 'Generated site 66 (seed 1): estuary harbour, coast facing 32 deg, 7 camera(s) and 4 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 34.4170629, lat_deg: 14.6379462}
land_file: gen-s1-066_land.geojson
domain: {lon_min_deg: 34.4078075, lat_min_deg: 14.630689, lon_max_deg: 34.4263189, lat_max_deg: 14.645203}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 168.3
    points:
    - [34.4190231, 14.6372025]
    - [34.398152, 14.6044277]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 34.414116, lat_deg: 14.6361201, height_m: 20.1, yaw_deg: 0.2, pitch_deg: 6.2,
  fx_px: 1279.9, fy_px: 1279.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 34.4141952, lat_deg: 14.6361952, height_m: 21.8, yaw_deg: 9.7, pitch_deg: 6.6,
  fx_px: 755.4, fy_px: 755.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 34.4141023, lat_deg: 14.6362101, height_m: 20.0, yaw_deg: 13.5, pitch_deg: 6.9,
  fx_px: 1523.8, fy_px: 1523.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 34.4133743, lat_deg: 14.6366104, height_m: 23.1, yaw_deg: 1.8, pitch_deg: 6.2,
  fx_px: 1607.8, fy_px: 1607.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 34.4205301, lat_deg: 14.6323572, height_m: 28.7, yaw_deg: 63.2, pitch_deg: 3.4,
  fx_px: 1641.5, fy_px: 1641.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 34.4207763, lat_deg: 14.6321189, height_m: 26.3, yaw_deg: 4.7, pitch_deg: 1.2,
  fx_px: 603.8, fy_px: 603.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 34.4209923, lat_deg: 14.6320447, height_m: 27.6, yaw_deg: 32.4, pitch_deg: 3.3,
  fx_px: 487.8, fy_px: 487.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 34.4177419, lat_deg: 14.6334191, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: 34.418168, lat_deg: 14.6374742, height_m: 6.0}
- {type: lidar, name: lidar_3, lon_deg: 34.4180886, lat_deg: 14.6373755, height_m: 6.8}
- {type: lidar, name: lidar_4, lon_deg: 34.4196532, lat_deg: 14.6365775, height_m: 7.9}
