# Generated site 195 (seed 2): estuary harbour, coast facing 199 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-195
description: 'Generated site 195 (seed 2): estuary harbour, coast facing 199 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -34.5697379, lat_deg: 51.377129}
land_file: gen-s2-195_land.geojson
domain: {lon_min_deg: -34.5839345, lat_min_deg: 51.3691242, lon_max_deg: -34.5555364, lat_max_deg: 51.3851319}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 201.4
    points:
    - [-34.5719659, 51.3793302]
    - [-34.5519255, 51.4152494]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -34.5737666, lat_deg: 51.3823424, height_m: 16.4, yaw_deg: 165.3, pitch_deg: 6.7,
  fx_px: 652.8, fy_px: 652.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -34.5610154, lat_deg: 51.3796008, height_m: 29.3, yaw_deg: 213.5, pitch_deg: 2.6,
  fx_px: 1764.5, fy_px: 1764.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -34.562511, lat_deg: 51.3800368, height_m: 13.7, yaw_deg: 189.6, pitch_deg: 6.9,
  fx_px: 679.4, fy_px: 679.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -34.5717909, lat_deg: 51.383367, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -34.5735851, lat_deg: 51.3799026, height_m: 6.6}
