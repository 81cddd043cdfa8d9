# Generated site 87 (seed 0): open harbour, coast facing 292 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-087
description: 'Generated site 87 (seed 0): open harbour, coast facing 292 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -86.16057, lat_deg: -48.0551001}
land_file: gen-s0-087_land.geojson
domain: {lon_min_deg: -86.1770222, lat_min_deg: -48.0645807, lon_max_deg: -86.1441239, lat_max_deg: -48.0456171}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.7
    points:
    - [-86.1591672, -48.0580134]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -86.1542742, lat_deg: -48.0531517, height_m: 34.4, yaw_deg: 311.0, pitch_deg: 4.6,
  fx_px: 725.4, fy_px: 725.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -86.1574337, lat_deg: -48.0576713, height_m: 31.8, yaw_deg: 305.4, pitch_deg: 5.3,
  fx_px: 733.8, fy_px: 733.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -86.1561561, lat_deg: -48.0558092, height_m: 21.9, yaw_deg: 317.8, pitch_deg: 7.2,
  fx_px: 1270.3, fy_px: 1270.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -86.1533796, lat_deg: -48.0506118, height_m: 31.0, yaw_deg: 323.6, pitch_deg: 6.4,
  fx_px: 1413.9, fy_px: 1413.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -86.1598458, lat_deg: -48.0615704, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: -86.1600115, lat_deg: -48.0577901, height_m: 7.6}
