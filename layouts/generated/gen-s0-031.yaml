# Generated site 31 (seed 0): basin harbour, coast facing 82 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-031
description: 'Generated site 31 (seed 0): basin harbour, coast facing 82 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -62.9655086, lat_deg: 20.7703598}
land_file: gen-s0-031_land.geojson
domain: {lon_min_deg: -62.9747794, lat_min_deg: 20.7628925, lon_max_deg: -62.956237, lat_max_deg: 20.7778266}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 345.1
    points:
    - [-62.9666991, 20.7732221]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -62.967723, lat_deg: 20.7673938, height_m: 21.3, yaw_deg: 80.1, pitch_deg: 3.0,
  fx_px: 762.0, fy_px: 762.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -62.9673992, lat_deg: 20.7662986, height_m: 10.7, yaw_deg: 68.8, pitch_deg: 3.5,
  fx_px: 491.9, fy_px: 491.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -62.9649558, lat_deg: 20.7754781, height_m: 7.0}
