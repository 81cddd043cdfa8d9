# Generated site 153 (seed 2): estuary harbour, coast facing 127 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-153
description: 'Generated site 153 (seed 2): estuary harbour, coast facing 127 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 127.9264608, lat_deg: 30.1338284}
land_file: gen-s2-153_land.geojson
domain: {lon_min_deg: 127.9147823, lat_min_deg: 30.1266599, lon_max_deg: 127.9381409, lat_max_deg: 30.1409958}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 180.1
    points:
    - [127.926267, 30.1369289]
    - [127.8872453, 30.1625038]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 127.9215477, lat_deg: 30.1345876, height_m: 31.0, yaw_deg: 121.7, pitch_deg: 4.9,
  fx_px: 462.5, fy_px: 462.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 127.919483, lat_deg: 30.1321516, height_m: 31.7, yaw_deg: 135.7, pitch_deg: 7.1,
  fx_px: 621.9, fy_px: 621.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 127.9253592, lat_deg: 30.1396612, height_m: 32.2, yaw_deg: 152.5, pitch_deg: 4.1,
  fx_px: 686.1, fy_px: 686.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 127.9225892, lat_deg: 30.1380401, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: 127.9254102, lat_deg: 30.1362863, height_m: 5.7}
