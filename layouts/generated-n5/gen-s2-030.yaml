# Generated site 30 (seed 2): basin harbour, coast facing 133 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-030
description: 'Generated site 30 (seed 2): basin harbour, coast facing 133 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -92.8986979, lat_deg: -34.6299089}
land_file: gen-s2-030_land.geojson
domain: {lon_min_deg: -92.9086405, lat_min_deg: -34.6369112, lon_max_deg: -92.8887569, lat_max_deg: -34.6229058}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 237.7
    points:
    - [-92.8984095, -34.6287476]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -92.9020863, lat_deg: -34.6296773, height_m: 25.2, yaw_deg: 118.0, pitch_deg: 4.3,
  fx_px: 1219.6, fy_px: 1219.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -92.9040007, lat_deg: -34.6312693, height_m: 29.2, yaw_deg: 133.8, pitch_deg: 1.4,
  fx_px: 2149.5, fy_px: 2149.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -92.8946448, lat_deg: -34.6233586, height_m: 34.8, yaw_deg: 125.0, pitch_deg: 2.9,
  fx_px: 488.8, fy_px: 488.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -92.8962297, lat_deg: -34.6286209, height_m: 7.6}
- {type: lidar, name: lidar_2, lon_deg: -92.896698, lat_deg: -34.6290922, height_m: 7.3}
