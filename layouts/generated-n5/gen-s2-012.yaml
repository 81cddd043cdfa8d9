# Generated site 12 (seed 2): estuary harbour, coast facing 314 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-012
description: 'Generated site 12 (seed 2): estuary harbour, coast facing 314 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -177.6150447, lat_deg: -4.248764}
land_file: gen-s2-012_land.geojson
domain: {lon_min_deg: -177.6261093, lat_min_deg: -4.2574771, lon_max_deg: -177.6039804, lat_max_deg: -4.2400507}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 175.8
    points:
    - [-177.613864, -4.2480157]
    - [-177.5798442, -4.2810682]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -177.6083002, lat_deg: -4.2471834, height_m: 30.7, yaw_deg: 339.1, pitch_deg: 6.1,
  fx_px: 2234.7, fy_px: 2234.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -177.6148388, lat_deg: -4.2535295, height_m: 29.1, yaw_deg: 325.8, pitch_deg: 3.6,
  fx_px: 721.6, fy_px: 721.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -177.6063831, lat_deg: -4.2454031, height_m: 20.8, yaw_deg: 325.6, pitch_deg: 4.7,
  fx_px: 619.3, fy_px: 619.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -177.6130715, lat_deg: -4.2474926, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -177.6099831, lat_deg: -4.2503922, height_m: 6.2}
