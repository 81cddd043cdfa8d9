# Generated site 99 (seed 0): basin harbour, coast facing 202 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-099
description: 'Generated site 99 (seed 0): basin harbour, coast facing 202 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -154.4615229, lat_deg: 59.6932798}
land_file: gen-s0-099_land.geojson
domain: {lon_min_deg: -154.4811115, lat_min_deg: 59.6840431, lon_max_deg: -154.4419236, lat_max_deg: 59.7025135}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 245.9
    points:
    - [-154.454676, 59.6924269]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -154.4537934, lat_deg: 59.693485, height_m: 18.4, yaw_deg: 206.9, pitch_deg: 3.4,
  fx_px: 1211.8, fy_px: 1211.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -154.4661882, lat_deg: 59.6960361, height_m: 9.5, yaw_deg: 227.9, pitch_deg: 6.2,
  fx_px: 1452.4, fy_px: 1452.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -154.466954, lat_deg: 59.696048, height_m: 24.9, yaw_deg: 194.6, pitch_deg: 3.6,
  fx_px: 2020.8, fy_px: 2020.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -154.4540207, lat_deg: 59.6908356, height_m: 5.5}
