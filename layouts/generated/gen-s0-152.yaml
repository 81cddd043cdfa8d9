# Generated site 152 (seed 0): estuary harbour, coast facing 76 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-152
description: 'Generated site 152 (seed 0): estuary harbour, coast facing 76 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -143.2747561, lat_deg: 58.1618748}
land_file: gen-s0-152_land.geojson
domain: {lon_min_deg: -143.2913061, lat_min_deg: 58.1533977, lon_max_deg: -143.2581983, lat_max_deg: 58.1703497}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 151.8
    points:
    - [-143.2771112, 58.1651992]
    - [-143.3473097, 58.1557344]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -143.2824628, lat_deg: 58.1609237, height_m: 11.8, yaw_deg: 78.7, pitch_deg: 5.0,
  fx_px: 470.7, fy_px: 470.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -143.2838469, lat_deg: 58.1651398, height_m: 15.3, yaw_deg: 66.2, pitch_deg: 1.1,
  fx_px: 1541.8, fy_px: 1541.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -143.2788372, lat_deg: 58.1545854, height_m: 31.8, yaw_deg: 94.3, pitch_deg: 3.6,
  fx_px: 2159.2, fy_px: 2159.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -143.2833785, lat_deg: 58.1621563, height_m: 10.7, yaw_deg: 92.2, pitch_deg: 1.8,
  fx_px: 610.0, fy_px: 610.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -143.2778187, lat_deg: 58.1658308, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -143.2852586, lat_deg: 58.1632989, height_m: 5.8}
