# Generated site 165 (seed 0): basin harbour, coast facing 36 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-165
description: 'Generated site 165 (seed 0): basin harbour, coast facing 36 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 49.8422225, lat_deg: 27.7328635}
land_file: gen-s0-165_land.geojson
domain: {lon_min_deg: 49.8325806, lat_min_deg: 27.7230244, lon_max_deg: 49.8518661, lat_max_deg: 27.7427019}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 249.1
    points:
    - [49.843464, 27.7293937]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 49.8453867, lat_deg: 27.7265134, height_m: 29.9, yaw_deg: 68.9, pitch_deg: 4.5,
  fx_px: 1725.9, fy_px: 1725.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 49.8405679, lat_deg: 27.7298996, height_m: 29.6, yaw_deg: 46.2, pitch_deg: 3.5,
  fx_px: 673.5, fy_px: 673.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 49.8429996, lat_deg: 27.7312512, height_m: 5.1}
