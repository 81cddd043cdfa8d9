# Generated site 22 (seed 2): estuary harbour, coast facing 1 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-022
description: 'Generated site 22 (seed 2): estuary harbour, coast facing 1 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -107.4314972, lat_deg: -3.5433597}
land_file: gen-s2-022_land.geojson
domain: {lon_min_deg: -107.4415486, lat_min_deg: -3.5523344, lon_max_deg: -107.4214461, lat_max_deg: -3.5343849}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 165.1
    points:
    - [-107.4281396, -3.5434661]
    - [-107.4288234, -3.5854072]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -107.4273777, lat_deg: -3.5455727, height_m: 13.9, yaw_deg: 18.5, pitch_deg: 6.6,
  fx_px: 464.7, fy_px: 464.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -107.4376605, lat_deg: -3.5444838, height_m: 27.5, yaw_deg: 3.9, pitch_deg: 2.0,
  fx_px: 2411.0, fy_px: 2411.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -107.4272409, lat_deg: -3.5455386, height_m: 23.6, yaw_deg: 29.6, pitch_deg: 3.8,
  fx_px: 1319.7, fy_px: 1319.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -107.4272864, lat_deg: -3.5463863, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: -107.428969, lat_deg: -3.5436605, height_m: 4.6}
