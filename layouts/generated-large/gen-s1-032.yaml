# Generated site 32 (seed 1): estuary harbour, coast facing 40 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-032
description: 'Generated site 32 (seed 1): estuary harbour, coast facing 40 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 48.881013, lat_deg: -2.4495485}
land_file: gen-s1-032_land.geojson
domain: {lon_min_deg: 48.8704018, lat_min_deg: -2.4591796, lon_max_deg: 48.891624, lat_max_deg: -2.4399173}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 202.4
    points:
    - [48.8825119, -2.451136]
    - [48.8541942, -2.4855987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 48.8791747, lat_deg: -2.4504113, height_m: 22.2, yaw_deg: 35.7, pitch_deg: 6.3,
  fx_px: 2086.3, fy_px: 2086.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 48.8792562, lat_deg: -2.4504373, height_m: 20.9, yaw_deg: 24.9, pitch_deg: 6.7,
  fx_px: 2599.5, fy_px: 2599.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 48.8788086, lat_deg: -2.4503934, height_m: 21.0, yaw_deg: 27.6, pitch_deg: 6.0,
  fx_px: 2467.3, fy_px: 2467.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 48.8793033, lat_deg: -2.4506429, height_m: 20.2, yaw_deg: 43.6, pitch_deg: 6.2,
  fx_px: 2572.8, fy_px: 2572.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 48.8763782, lat_deg: -2.4479483, height_m: 14.4, yaw_deg: 66.2, pitch_deg: 5.6,
  fx_px: 632.6, fy_px: 632.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 48.8848517, lat_deg: -2.4555731, height_m: 29.6, yaw_deg: 5.9, pitch_deg: 6.5,
  fx_px: 1180.4, fy_px: 1180.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 48.8846182, lat_deg: -2.4553944, height_m: 18.6, yaw_deg: 12.9, pitch_deg: 3.9,
  fx_px: 702.2, fy_px: 702.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 48.8793383, lat_deg: -2.4506029, height_m: 29.6, yaw_deg: 57.4, pitch_deg: 1.5,
  fx_px: 552.5, fy_px: 552.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 48.8832697, lat_deg: -2.4520357, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: 48.8832426, lat_deg: -2.4520132, height_m: 6.8}
- {type: lidar, name: lidar_3, lon_deg: 48.8813266, lat_deg: -2.4545288, height_m: 5.5}
