# Generated site 184 (seed 2): basin harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-184
description: 'Generated site 184 (seed 2): basin harbour, coast facing 114 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -31.298526, lat_deg: -55.9512747}
land_file: gen-s2-184_land.geojson
domain: {lon_min_deg: -31.31797, lat_min_deg: -55.9608228, lon_max_deg: -31.2790915, lat_max_deg: -55.9417236}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 293.9
    points:
    - [-31.3025118, -55.9526473]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -31.3001823, lat_deg: -55.9457793, height_m: 17.4, yaw_deg: 145.5, pitch_deg: 2.5,
  fx_px: 1465.0, fy_px: 1465.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -31.3050225, lat_deg: -55.9521791, height_m: 21.6, yaw_deg: 123.2, pitch_deg: 2.1,
  fx_px: 717.3, fy_px: 717.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -31.3043568, lat_deg: -55.951623, height_m: 32.2, yaw_deg: 136.3, pitch_deg: 4.7,
  fx_px: 653.1, fy_px: 653.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -31.2986692, lat_deg: -55.9518014, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -31.2991733, lat_deg: -55.9525326, height_m: 7.1}
