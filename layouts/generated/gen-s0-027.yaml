# Generated site 27 (seed 0): estuary harbour, coast facing 212 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-027
description: 'Generated site 27 (seed 0): estuary harbour, coast facing 212 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 11.9633541, lat_deg: -35.8668632}
land_file: gen-s0-027_land.geojson
domain: {lon_min_deg: 11.9493788, lat_min_deg: -35.8756508, lon_max_deg: 11.9773262, lat_max_deg: -35.8580739}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 158.3
    points:
    - [11.9609247, -35.8662262]
    - [11.9917712, -35.825302]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 11.9678375, lat_deg: -35.8668295, height_m: 21.5, yaw_deg: 210.8, pitch_deg: 2.9,
  fx_px: 691.9, fy_px: 691.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 11.9668864, lat_deg: -35.8664853, height_m: 23.9, yaw_deg: 230.0, pitch_deg: 7.3,
  fx_px: 476.0, fy_px: 476.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 11.9676254, lat_deg: -35.86673, height_m: 33.7, yaw_deg: 197.7, pitch_deg: 4.6,
  fx_px: 1734.3, fy_px: 1734.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 11.9589983, lat_deg: -35.8615293, height_m: 22.4, yaw_deg: 182.7, pitch_deg: 5.0,
  fx_px: 1803.5, fy_px: 1803.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 11.9659923, lat_deg: -35.8661794, height_m: 25.6, yaw_deg: 185.2, pitch_deg: 5.6,
  fx_px: 589.0, fy_px: 589.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 11.9618462, lat_deg: -35.8664435, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 11.9602697, lat_deg: -35.8656557, height_m: 4.3}
