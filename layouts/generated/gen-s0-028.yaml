# Generated site 28 (seed 0): estuary harbour, coast facing 118 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-028
description: 'Generated site 28 (seed 0): estuary harbour, coast facing 118 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 175.2252702, lat_deg: -41.6084827}
land_file: gen-s0-028_land.geojson
domain: {lon_min_deg: 175.2109447, lat_min_deg: -41.6181607, lon_max_deg: 175.2395915, lat_max_deg: -41.5988029}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 195.3
    points:
    - [175.2273531, -41.6042521]
    - [175.1744993, -41.5833987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 175.2212518, lat_deg: -41.6103964, height_m: 23.5, yaw_deg: 147.1, pitch_deg: 1.1,
  fx_px: 2107.5, fy_px: 2107.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 175.2237582, lat_deg: -41.6054877, height_m: 28.4, yaw_deg: 143.9, pitch_deg: 2.3,
  fx_px: 2022.4, fy_px: 2022.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 175.2268155, lat_deg: -41.6018183, height_m: 22.6, yaw_deg: 148.1, pitch_deg: 6.2,
  fx_px: 520.4, fy_px: 520.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 175.2236159, lat_deg: -41.6059137, height_m: 30.8, yaw_deg: 149.1, pitch_deg: 3.0,
  fx_px: 1299.3, fy_px: 1299.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 175.22766, lat_deg: -41.6007663, height_m: 20.9, yaw_deg: 131.2, pitch_deg: 4.1,
  fx_px: 1703.4, fy_px: 1703.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 175.2190038, lat_deg: -41.6121297, height_m: 20.4, yaw_deg: 147.0, pitch_deg: 2.9,
  fx_px: 683.0, fy_px: 683.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 175.2277955, lat_deg: -41.6031745, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: 175.2264222, lat_deg: -41.6051371, height_m: 7.0}
