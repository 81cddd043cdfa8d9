# Generated site 144 (seed 2): estuary harbour, coast facing 7 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-144
description: 'Generated site 144 (seed 2): estuary harbour, coast facing 7 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 50.1092216, lat_deg: -45.2727533}
land_file: gen-s2-144_land.geojson
domain: {lon_min_deg: 50.0956129, lat_min_deg: -45.2818086, lon_max_deg: 50.122826, lat_max_deg: -45.2636964}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 183.9
    points:
    - [50.1062594, -45.2720923]
    - [50.0989212, -45.3123274]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 50.1154922, lat_deg: -45.2744545, height_m: 11.0, yaw_deg: 352.9, pitch_deg: 1.5,
  fx_px: 1177.4, fy_px: 1177.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 50.1150061, lat_deg: -45.2745201, height_m: 20.2, yaw_deg: 333.4, pitch_deg: 7.5,
  fx_px: 689.7, fy_px: 689.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 50.1115379, lat_deg: -45.2743349, height_m: 21.6, yaw_deg: 14.4, pitch_deg: 2.2,
  fx_px: 551.6, fy_px: 551.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 50.107616, lat_deg: -45.2724242, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: 50.1071313, lat_deg: -45.2756879, height_m: 8.0}
