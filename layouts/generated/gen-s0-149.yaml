# Generated site 149 (seed 0): basin harbour, coast facing 64 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-149
description: 'Generated site 149 (seed 0): basin harbour, coast facing 64 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 80.6633434, lat_deg: 58.1184699}
land_file: gen-s0-149_land.geojson
domain: {lon_min_deg: 80.6480046, lat_min_deg: 58.1119352, lon_max_deg: 80.6786877, lat_max_deg: 58.1250028}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 230.6
    points:
    - [80.6625866, 58.1174591]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 80.6641689, lat_deg: 58.1134907, height_m: 33.5, yaw_deg: 46.6, pitch_deg: 6.3,
  fx_px: 513.0, fy_px: 513.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 80.6602399, lat_deg: 58.1173101, height_m: 10.3, yaw_deg: 35.6, pitch_deg: 3.8,
  fx_px: 534.8, fy_px: 534.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 80.6643943, lat_deg: 58.1186501, height_m: 4.0}
