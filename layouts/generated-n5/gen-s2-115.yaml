# Generated site 115 (seed 2): open harbour, coast facing 50 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-115
description: 'Generated site 115 (seed 2): open harbour, coast facing 50 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 122.6514342, lat_deg: -2.6758216}
land_file: gen-s2-115_land.geojson
domain: {lon_min_deg: 122.6399469, lat_min_deg: -2.683271, lon_max_deg: 122.6629213, lat_max_deg: -2.668372}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 260.1
    points:
    - [122.6483836, -2.6740944]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 122.6532161, lat_deg: -2.6812368, height_m: 28.7, yaw_deg: 63.4, pitch_deg: 4.7,
  fx_px: 490.8, fy_px: 490.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 122.6463768, lat_deg: -2.6731837, height_m: 13.4, yaw_deg: 16.8, pitch_deg: 1.0,
  fx_px: 1504.0, fy_px: 1504.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 122.6498978, lat_deg: -2.6770766, height_m: 31.2, yaw_deg: 77.6, pitch_deg: 3.6,
  fx_px: 745.0, fy_px: 745.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 122.6472088, lat_deg: -2.6743753, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 122.6491225, lat_deg: -2.6734727, height_m: 7.1}
