# Generated site 16 (seed 1): estuary harbour, coast facing 104 deg, 7 camera(s) and 4 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-016
description: 'Generated site 16 (seed 1): estuary harbour, coast facing 104 deg, 7 camera(s) and 4 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 58.9903346, lat_deg: -10.6011657}
land_file: gen-s1-016_land.geojson
domain: {lon_min_deg: 58.9820188, lat_min_deg: -10.6090406, lon_max_deg: 58.9986501, lat_max_deg: -10.5932906}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 204.7
    points:
    - [58.9905938, -10.6048338]
    - [58.9557204, -10.5964294]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 58.988906, lat_deg: -10.6018167, height_m: 16.1, yaw_deg: 79.4, pitch_deg: 7.4,
  fx_px: 2064.8, fy_px: 2064.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 58.9887803, lat_deg: -10.6015871, height_m: 18.2, yaw_deg: 78.6, pitch_deg: 7.1,
  fx_px: 2416.9, fy_px: 2416.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 58.9890591, lat_deg: -10.6010818, height_m: 22.7, yaw_deg: 120.0, pitch_deg: 2.2,
  fx_px: 2364.3, fy_px: 2364.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 58.9891398, lat_deg: -10.6005951, height_m: 21.9, yaw_deg: 124.0, pitch_deg: 2.8,
  fx_px: 2142.5, fy_px: 2142.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 58.9902956, lat_deg: -10.5949916, height_m: 29.6, yaw_deg: 131.9, pitch_deg: 7.6,
  fx_px: 1346.1, fy_px: 1346.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 58.9898472, lat_deg: -10.5968612, height_m: 12.1, yaw_deg: 70.7, pitch_deg: 4.3,
  fx_px: 1512.2, fy_px: 1512.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 58.9900773, lat_deg: -10.5963566, height_m: 26.9, yaw_deg: 71.6, pitch_deg: 7.2,
  fx_px: 541.7, fy_px: 541.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 58.9906718, lat_deg: -10.6036383, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 58.986404, lat_deg: -10.6051241, height_m: 4.6}
- {type: lidar, name: lidar_3, lon_deg: 58.9901075, lat_deg: -10.6059308, height_m: 6.5}
- {type: lidar, name: lidar_4, lon_deg: 58.9900967, lat_deg: -10.6059163, height_m: 6.5}
