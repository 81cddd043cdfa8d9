# Generated site 2 (seed 0): open harbour, coast facing 118 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-002
description: 'Generated site 2 (seed 0): open harbour, coast facing 118 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -35.1223949, lat_deg: 12.1547047}
land_file: gen-s0-002_land.geojson
domain: {lon_min_deg: -35.1311969, lat_min_deg: 12.1479599, lon_max_deg: -35.1135924, lat_max_deg: 12.1614494}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 228.5
    points:
    - [-35.1242059, 12.1583507]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -35.1244845, lat_deg: 12.1597331, height_m: 10.1, yaw_deg: 100.5, pitch_deg: 2.2,
  fx_px: 2470.5, fy_px: 2470.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -35.1270023, lat_deg: 12.1549167, height_m: 12.8, yaw_deg: 132.1, pitch_deg: 5.6,
  fx_px: 470.4, fy_px: 470.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -35.1235913, lat_deg: 12.1580333, height_m: 5.7}
