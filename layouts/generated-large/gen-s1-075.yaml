# Generated site 75 (seed 1): estuary harbour, coast facing 286 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-075
description: 'Generated site 75 (seed 1): estuary harbour, coast facing 286 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -169.933196, lat_deg: -2.0126792}
land_file: gen-s1-075_land.geojson
domain: {lon_min_deg: -169.941364, lat_min_deg: -2.0217198, lon_max_deg: -169.925028, lat_max_deg: -2.0036385}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 174.2
    points:
    - [-169.932195, -2.0161759]
    - [-169.8962333, -2.0268505]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -169.9299819, lat_deg: -2.0158453, height_m: 11.1, yaw_deg: 255.8, pitch_deg: 4.5,
  fx_px: 593.4, fy_px: 593.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -169.9297526, lat_deg: -2.0154584, height_m: 13.8, yaw_deg: 256.3, pitch_deg: 4.5,
  fx_px: 612.7, fy_px: 612.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -169.9306535, lat_deg: -2.0179613, height_m: 28.0, yaw_deg: 309.8, pitch_deg: 7.2,
  fx_px: 1377.3, fy_px: 1377.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -169.9291819, lat_deg: -2.0135887, height_m: 13.6, yaw_deg: 307.3, pitch_deg: 4.5,
  fx_px: 545.8, fy_px: 545.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -169.9293331, lat_deg: -2.014191, height_m: 27.3, yaw_deg: 277.1, pitch_deg: 6.2,
  fx_px: 1670.8, fy_px: 1670.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -169.9317417, lat_deg: -2.0153648, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: -169.9291365, lat_deg: -2.0160541, height_m: 4.3}
