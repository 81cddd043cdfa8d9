# Generated site 162 (seed 0): estuary harbour, coast facing 329 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-162
description: 'Generated site 162 (seed 0): estuary harbour, coast facing 329 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -93.4188044, lat_deg: 48.2688443}
land_file: gen-s0-162_land.geojson
domain: {lon_min_deg: -93.4347503, lat_min_deg: 48.2609894, lon_max_deg: -93.4028537, lat_max_deg: 48.276697}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 149.6
    points:
    - [-93.4188895, 48.2681523]
    - [-93.3843824, 48.2294623]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -93.4143274, lat_deg: 48.2673273, height_m: 31.1, yaw_deg: 346.2, pitch_deg: 4.0,
  fx_px: 672.7, fy_px: 672.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -93.4181321, lat_deg: 48.2652842, height_m: 15.5, yaw_deg: 323.5, pitch_deg: 3.5,
  fx_px: 2299.8, fy_px: 2299.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -93.4196192, lat_deg: 48.2676212, height_m: 6.2}
