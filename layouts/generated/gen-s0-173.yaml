# Generated site 173 (seed 0): estuary harbour, coast facing 96 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-173
description: 'Generated site 173 (seed 0): estuary harbour, coast facing 96 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 55.4924226, lat_deg: 22.4684782}
land_file: gen-s0-173_land.geojson
domain: {lon_min_deg: 55.4830869, lat_min_deg: 22.4600749, lon_max_deg: 55.5017594, lat_max_deg: 22.4768809}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 159.2
    points:
    - [55.4909641, 22.4660311]
    - [55.451241, 22.4698318]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 55.4889937, lat_deg: 22.4714151, height_m: 13.9, yaw_deg: 82.5, pitch_deg: 5.2,
  fx_px: 514.1, fy_px: 514.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 55.4886779, lat_deg: 22.4694553, height_m: 28.5, yaw_deg: 78.7, pitch_deg: 7.1,
  fx_px: 2294.7, fy_px: 2294.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 55.4881331, lat_deg: 22.4647083, height_m: 28.6, yaw_deg: 105.6, pitch_deg: 5.2,
  fx_px: 2014.0, fy_px: 2014.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 55.4885892, lat_deg: 22.4692734, height_m: 14.4, yaw_deg: 122.9, pitch_deg: 7.2,
  fx_px: 1931.7, fy_px: 1931.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 55.4880693, lat_deg: 22.4640227, height_m: 19.3, yaw_deg: 121.5, pitch_deg: 6.5,
  fx_px: 1923.6, fy_px: 1923.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 55.4885875, lat_deg: 22.4691028, height_m: 28.0, yaw_deg: 81.0, pitch_deg: 5.6,
  fx_px: 1260.0, fy_px: 1260.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 55.4879933, lat_deg: 22.4633896, height_m: 15.7, yaw_deg: 74.7, pitch_deg: 3.9,
  fx_px: 503.7, fy_px: 503.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 55.4906564, lat_deg: 22.4652827, height_m: 5.8}
