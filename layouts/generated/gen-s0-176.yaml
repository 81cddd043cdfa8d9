# Generated site 176 (seed 0): basin harbour, coast facing 161 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-176
description: 'Generated site 176 (seed 0): basin harbour, coast facing 161 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 155.60987, lat_deg: -23.5557769}
land_file: gen-s0-176_land.geojson
domain: {lon_min_deg: 155.5993795, lat_min_deg: -23.5624593, lon_max_deg: 155.6203594, lat_max_deg: -23.5490939}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 277.1
    points:
    - [155.6105103, -23.5554945]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 155.6120972, lat_deg: -23.5540966, height_m: 21.3, yaw_deg: 190.1, pitch_deg: 7.2,
  fx_px: 489.5, fy_px: 489.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 155.611393, lat_deg: -23.553903, height_m: 17.4, yaw_deg: 193.5, pitch_deg: 1.8,
  fx_px: 1777.3, fy_px: 1777.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 155.6116066, lat_deg: -23.5571389, height_m: 5.5}
