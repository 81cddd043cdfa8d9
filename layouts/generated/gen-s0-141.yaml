# Generated site 141 (seed 0): basin harbour, coast facing 340 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-141
description: 'Generated site 141 (seed 0): basin harbour, coast facing 340 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 171.6211979, lat_deg: 37.509426}
land_file: gen-s0-141_land.geojson
domain: {lon_min_deg: 171.6107785, lat_min_deg: 37.5024842, lon_max_deg: 171.6316192, lat_max_deg: 37.5163669}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 240.6
    points:
    - [171.6231867, 37.5096745]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 171.6202733, lat_deg: 37.5075159, height_m: 10.5, yaw_deg: 8.7, pitch_deg: 4.8,
  fx_px: 2080.8, fy_px: 2080.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 171.6270677, lat_deg: 37.509614, height_m: 10.2, yaw_deg: 348.3, pitch_deg: 4.6,
  fx_px: 1528.3, fy_px: 1528.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 171.6202727, lat_deg: 37.5076256, height_m: 33.2, yaw_deg: 5.4, pitch_deg: 7.2,
  fx_px: 1807.4, fy_px: 1807.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 171.6260838, lat_deg: 37.5094792, height_m: 17.7, yaw_deg: 7.4, pitch_deg: 4.0,
  fx_px: 1495.4, fy_px: 1495.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 171.6235675, lat_deg: 37.5085658, height_m: 29.8, yaw_deg: 3.0, pitch_deg: 1.8,
  fx_px: 1449.3, fy_px: 1449.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 171.6211148, lat_deg: 37.5105056, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: 171.6217476, lat_deg: 37.5107275, height_m: 5.5}
