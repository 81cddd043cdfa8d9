# Generated site 41 (seed 2): estuary harbour, coast facing 177 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-041
description: 'Generated site 41 (seed 2): estuary harbour, coast facing 177 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 39.979322, lat_deg: 41.0503264}
land_file: gen-s2-041_land.geojson
domain: {lon_min_deg: 39.9679664, lat_min_deg: 41.0418406, lon_max_deg: 39.9906805, lat_max_deg: 41.0588111}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 189.9
    points:
    - [39.9780793, 41.0490837]
    - [39.9752021, 41.0862574]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 39.9849397, lat_deg: 41.0521446, height_m: 13.4, yaw_deg: 161.7, pitch_deg: 7.5,
  fx_px: 1370.4, fy_px: 1370.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 39.9744306, lat_deg: 41.0521159, height_m: 34.7, yaw_deg: 199.2, pitch_deg: 4.7,
  fx_px: 684.2, fy_px: 684.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 39.9812836, lat_deg: 41.0519039, height_m: 13.1, yaw_deg: 185.9, pitch_deg: 5.1,
  fx_px: 1202.2, fy_px: 1202.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 39.9794283, lat_deg: 41.0493509, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 39.9762719, lat_deg: 41.0532088, height_m: 6.9}
