# Generated site 93 (seed 0): basin harbour, coast facing 21 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-093
description: 'Generated site 93 (seed 0): basin harbour, coast facing 21 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 68.0216403, lat_deg: 42.4589232}
land_file: gen-s0-093_land.geojson
domain: {lon_min_deg: 68.0069416, lat_min_deg: 42.4518486, lon_max_deg: 68.0363422, lat_max_deg: 42.4659959}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 307.4
    points:
    - [68.0222208, 42.4569987]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 68.0151513, lat_deg: 42.4571647, height_m: 23.9, yaw_deg: 30.1, pitch_deg: 5.0,
  fx_px: 1644.3, fy_px: 1644.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 68.0171209, lat_deg: 42.4565347, height_m: 27.7, yaw_deg: 45.4, pitch_deg: 1.3,
  fx_px: 1468.4, fy_px: 1468.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 68.0231081, lat_deg: 42.4549374, height_m: 27.7, yaw_deg: 47.7, pitch_deg: 6.1,
  fx_px: 1439.2, fy_px: 1439.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 68.0254036, lat_deg: 42.4541623, height_m: 18.3, yaw_deg: 47.3, pitch_deg: 2.9,
  fx_px: 2302.1, fy_px: 2302.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 68.021706, lat_deg: 42.4553682, height_m: 10.9, yaw_deg: 30.7, pitch_deg: 1.1,
  fx_px: 1372.7, fy_px: 1372.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 68.0231572, lat_deg: 42.454947, height_m: 13.6, yaw_deg: 349.9, pitch_deg: 5.0,
  fx_px: 1705.9, fy_px: 1705.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 68.0214566, lat_deg: 42.4591654, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: 68.02096, lat_deg: 42.4592668, height_m: 4.7}
