# Generated site 47 (seed 0): basin harbour, coast facing 342 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-047
description: 'Generated site 47 (seed 0): basin harbour, coast facing 342 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -24.7649734, lat_deg: 56.8353577}
land_file: gen-s0-047_land.geojson
domain: {lon_min_deg: -24.7815014, lat_min_deg: 56.8288532, lon_max_deg: -24.7484397, lat_max_deg: 56.84186}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 276.8
    points:
    - [-24.7669438, 56.8330734]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -24.7663781, lat_deg: 56.8318056, height_m: 22.0, yaw_deg: 331.4, pitch_deg: 1.4,
  fx_px: 508.1, fy_px: 508.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -24.767783, lat_deg: 56.8314252, height_m: 33.1, yaw_deg: 311.2, pitch_deg: 5.6,
  fx_px: 1247.6, fy_px: 1247.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -24.7572239, lat_deg: 56.8330599, height_m: 8.1, yaw_deg: 312.6, pitch_deg: 7.3,
  fx_px: 1439.8, fy_px: 1439.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -24.7616181, lat_deg: 56.8327562, height_m: 33.5, yaw_deg: 323.0, pitch_deg: 6.4,
  fx_px: 1881.9, fy_px: 1881.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -24.7705536, lat_deg: 56.8338907, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: -24.7694519, lat_deg: 56.8341256, height_m: 4.5}
