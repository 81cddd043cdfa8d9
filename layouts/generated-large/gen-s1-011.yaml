# Generated site 11 (seed 1): open harbour, coast facing 114 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-011
description: 'Generated site 11 (seed 1): open harbour, coast facing 114 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 0.0776175, lat_deg: 25.4456903}
land_file: gen-s1-011_land.geojson
domain: {lon_min_deg: 0.0661091, lat_min_deg: 25.4371225, lon_max_deg: 0.0891275, lat_max_deg: 25.4542573}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 231.2
    points:
    - [0.0737018, 25.4431367]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 0.0721584, lat_deg: 25.4416442, height_m: 29.2, yaw_deg: 138.9, pitch_deg: 6.5,
  fx_px: 2512.7, fy_px: 2512.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 0.0720441, lat_deg: 25.4416174, height_m: 30.6, yaw_deg: 130.7, pitch_deg: 6.0,
  fx_px: 2230.1, fy_px: 2230.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 0.072185, lat_deg: 25.4420934, height_m: 20.1, yaw_deg: 142.4, pitch_deg: 2.5,
  fx_px: 746.3, fy_px: 746.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 0.0729595, lat_deg: 25.4436336, height_m: 11.4, yaw_deg: 126.8, pitch_deg: 6.2,
  fx_px: 527.0, fy_px: 527.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 0.0761767, lat_deg: 25.4500647, height_m: 30.2, yaw_deg: 115.7, pitch_deg: 1.2,
  fx_px: 1266.0, fy_px: 1266.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 0.0731143, lat_deg: 25.4439651, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 0.0744124, lat_deg: 25.4428512, height_m: 5.3}
