# Generated site 121 (seed 0): open harbour, coast facing 102 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-121
description: 'Generated site 121 (seed 0): open harbour, coast facing 102 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 71.5070235, lat_deg: 57.4879634}
land_file: gen-s0-121_land.geojson
domain: {lon_min_deg: 71.4865757, lat_min_deg: 57.4795846, lon_max_deg: 71.5274806, lat_max_deg: 57.4963388}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 246.7
    points:
    - [71.4986114, 57.4847454]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 71.4977135, lat_deg: 57.486346, height_m: 20.0, yaw_deg: 133.0, pitch_deg: 4.5,
  fx_px: 1584.0, fy_px: 1584.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 71.499885, lat_deg: 57.4887886, height_m: 16.8, yaw_deg: 83.7, pitch_deg: 2.1,
  fx_px: 2127.1, fy_px: 2127.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 71.5021496, lat_deg: 57.4940204, height_m: 29.8, yaw_deg: 83.5, pitch_deg: 1.3,
  fx_px: 1485.3, fy_px: 1485.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 71.4997611, lat_deg: 57.49262, height_m: 15.1, yaw_deg: 73.1, pitch_deg: 4.7,
  fx_px: 2089.7, fy_px: 2089.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 71.5001406, lat_deg: 57.4845719, height_m: 6.4}
