# Generated site 55 (seed 0): estuary harbour, coast facing 12 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-055
description: 'Generated site 55 (seed 0): estuary harbour, coast facing 12 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -167.7588419, lat_deg: 30.4395775}
land_file: gen-s0-055_land.geojson
domain: {lon_min_deg: -167.7706949, lat_min_deg: 30.4320163, lon_max_deg: -167.7469871, lat_max_deg: 30.4471376}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 172.6
    points:
    - [-167.7553379, 30.439736]
    - [-167.7659035, 30.3972668]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -167.7606726, lat_deg: 30.4379729, height_m: 30.4, yaw_deg: 40.1, pitch_deg: 4.5,
  fx_px: 1405.7, fy_px: 1405.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -167.7543616, lat_deg: 30.4370452, height_m: 14.4, yaw_deg: 22.0, pitch_deg: 2.8,
  fx_px: 1631.2, fy_px: 1631.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -167.7601654, lat_deg: 30.4378276, height_m: 15.7, yaw_deg: 18.7, pitch_deg: 2.5,
  fx_px: 602.2, fy_px: 602.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -167.7534716, lat_deg: 30.4368606, height_m: 13.9, yaw_deg: 21.8, pitch_deg: 6.6,
  fx_px: 2211.6, fy_px: 2211.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -167.7543927, lat_deg: 30.4393471, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -167.7551465, lat_deg: 30.4359015, height_m: 4.6}
