# Generated site 106 (seed 1): estuary harbour, coast facing 246 deg, 9 camera(s) and 4 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-106
description: 'Generated site 106 (seed 1): estuary harbour, coast facing 246 deg, 9 camera(s) and 4 LiDAR(s) (3
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 113.0720522, lat_deg: 31.6352135}
land_file: gen-s1-106_land.geojson
domain: {lon_min_deg: 113.0614839, lat_min_deg: 31.6287373, lon_max_deg: 113.082622, lat_max_deg: 31.6416889}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 171.2
    points:
    - [113.0748555, 31.6352176]
    - [113.1158568, 31.6505991]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 113.0764505, lat_deg: 31.6369958, height_m: 26.2, yaw_deg: 250.7, pitch_deg: 7.1,
  fx_px: 1630.7, fy_px: 1630.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 113.0768996, lat_deg: 31.6371147, height_m: 25.3, yaw_deg: 260.1, pitch_deg: 7.4,
  fx_px: 1597.2, fy_px: 1597.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 113.0796893, lat_deg: 31.6326592, height_m: 30.4, yaw_deg: 270.6, pitch_deg: 6.1,
  fx_px: 1298.7, fy_px: 1298.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 113.0798195, lat_deg: 31.6326855, height_m: 31.5, yaw_deg: 276.4, pitch_deg: 5.4,
  fx_px: 1478.8, fy_px: 1478.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 113.0752217, lat_deg: 31.6390972, height_m: 15.9, yaw_deg: 266.0, pitch_deg: 7.0,
  fx_px: 618.1, fy_px: 618.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 113.0752937, lat_deg: 31.6386961, height_m: 30.3, yaw_deg: 253.1, pitch_deg: 5.9,
  fx_px: 2586.7, fy_px: 2586.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 113.0794778, lat_deg: 31.632703, height_m: 24.4, yaw_deg: 266.2, pitch_deg: 3.7,
  fx_px: 477.5, fy_px: 477.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 113.0747859, lat_deg: 31.6404231, height_m: 34.1, yaw_deg: 267.8, pitch_deg: 3.8,
  fx_px: 557.2, fy_px: 557.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 113.0747461, lat_deg: 31.6406148, height_m: 34.3, yaw_deg: 263.2, pitch_deg: 2.6,
  fx_px: 673.0, fy_px: 673.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 113.0746665, lat_deg: 31.6361025, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: 113.078134, lat_deg: 31.6374944, height_m: 4.1}
- {type: lidar, name: lidar_3, lon_deg: 113.0754886, lat_deg: 31.6344993, height_m: 8.0}
- {type: lidar, name: lidar_4, lon_deg: 113.0754389, lat_deg: 31.6345288, height_m: 7.1}
