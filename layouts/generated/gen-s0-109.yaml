# Generated site 109 (seed 0): estuary harbour, coast facing 315 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-109
description: 'Generated site 109 (seed 0): estuary harbour, coast facing 315 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -42.911448, lat_deg: 36.351383}
land_file: gen-s0-109_land.geojson
domain: {lon_min_deg: -42.9229957, lat_min_deg: 36.3447147, lon_max_deg: -42.8998983, lat_max_deg: 36.3580502}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 143.5
    points:
    - [-42.9099071, 36.3502115]
    - [-42.8757479, 36.3226509]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -42.907761, lat_deg: 36.3494799, height_m: 19.5, yaw_deg: 339.5, pitch_deg: 2.8,
  fx_px: 671.1, fy_px: 671.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -42.9143472, lat_deg: 36.345117, height_m: 14.6, yaw_deg: 338.2, pitch_deg: 7.0,
  fx_px: 586.2, fy_px: 586.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -42.9125755, lat_deg: 36.3459538, height_m: 13.1, yaw_deg: 338.0, pitch_deg: 5.8,
  fx_px: 729.6, fy_px: 729.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -42.9074691, lat_deg: 36.3498132, height_m: 28.0, yaw_deg: 324.0, pitch_deg: 7.1,
  fx_px: 1807.7, fy_px: 1807.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -42.9049887, lat_deg: 36.351188, height_m: 28.9, yaw_deg: 284.3, pitch_deg: 7.1,
  fx_px: 1531.0, fy_px: 1531.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -42.9054255, lat_deg: 36.3509785, height_m: 28.0, yaw_deg: 297.7, pitch_deg: 5.9,
  fx_px: 2362.5, fy_px: 2362.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -42.9102711, lat_deg: 36.3496226, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: -42.9091802, lat_deg: 36.3505078, height_m: 6.3}
