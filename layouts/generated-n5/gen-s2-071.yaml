# Generated site 71 (seed 2): basin harbour, coast facing 129 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-071
description: 'Generated site 71 (seed 2): basin harbour, coast facing 129 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 67.1690671, lat_deg: -17.7884759}
land_file: gen-s2-071_land.geojson
domain: {lon_min_deg: 67.1604595, lat_min_deg: -17.7975555, lon_max_deg: 67.1776739, lat_max_deg: -17.779396}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.6
    points:
    - [67.1675767, -17.7909177]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 67.1667698, lat_deg: -17.7886571, height_m: 9.0, yaw_deg: 138.0, pitch_deg: 7.5,
  fx_px: 1591.6, fy_px: 1591.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 67.1663909, lat_deg: -17.7895536, height_m: 22.2, yaw_deg: 140.1, pitch_deg: 7.1,
  fx_px: 1155.1, fy_px: 1155.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 67.1679637, lat_deg: -17.7873487, height_m: 25.7, yaw_deg: 101.2, pitch_deg: 3.6,
  fx_px: 2091.2, fy_px: 2091.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 67.1701, lat_deg: -17.7908268, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: 67.1696893, lat_deg: -17.7913779, height_m: 6.6}
