# Generated site 109 (seed 2): estuary harbour, coast facing 266 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-109
description: 'Generated site 109 (seed 2): estuary harbour, coast facing 266 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 13.5740035, lat_deg: -6.6484781}
land_file: gen-s2-109_land.geojson
domain: {lon_min_deg: 13.5643313, lat_min_deg: -6.6578877, lon_max_deg: 13.5836753, lat_max_deg: -6.6390683}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.9
    points:
    - [13.5741431, -6.6491819]
    - [13.6153599, -6.6460442]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 13.575417, lat_deg: -6.6418843, height_m: 21.6, yaw_deg: 235.4, pitch_deg: 5.6,
  fx_px: 563.0, fy_px: 563.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 13.576509, lat_deg: -6.6539293, height_m: 22.2, yaw_deg: 238.7, pitch_deg: 7.4,
  fx_px: 519.1, fy_px: 519.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 13.5766499, lat_deg: -6.646691, height_m: 15.8, yaw_deg: 276.8, pitch_deg: 5.0,
  fx_px: 1190.4, fy_px: 1190.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 13.5780761, lat_deg: -6.6480857, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 13.5742954, lat_deg: -6.6484423, height_m: 6.8}
