# Generated site 90 (seed 2): estuary harbour, coast facing 263 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-090
description: 'Generated site 90 (seed 2): estuary harbour, coast facing 263 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 112.8812054, lat_deg: -37.445884}
land_file: gen-s2-090_land.geojson
domain: {lon_min_deg: 112.8709189, lat_min_deg: -37.4552193, lon_max_deg: 112.8914892, lat_max_deg: -37.4365479}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 167.7
    points:
    - [112.8800797, -37.4432261]
    - [112.9294115, -37.4383117]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 112.8834716, lat_deg: -37.4415868, height_m: 23.7, yaw_deg: 276.9, pitch_deg: 5.3,
  fx_px: 690.3, fy_px: 690.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 112.8850082, lat_deg: -37.4513926, height_m: 23.1, yaw_deg: 256.5, pitch_deg: 2.1,
  fx_px: 1359.9, fy_px: 1359.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 112.8841159, lat_deg: -37.4481176, height_m: 28.2, yaw_deg: 272.0, pitch_deg: 5.2,
  fx_px: 1527.1, fy_px: 1527.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 112.880205, lat_deg: -37.4423526, height_m: 4.1}
- {type: lidar, name: lidar_2, lon_deg: 112.8844781, lat_deg: -37.4418559, height_m: 4.7}
