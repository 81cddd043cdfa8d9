# Generated site 119 (seed 0): basin harbour, coast facing 316 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-119
description: 'Generated site 119 (seed 0): basin harbour, coast facing 316 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -134.8899887, lat_deg: 27.1693344}
land_file: gen-s0-119_land.geojson
domain: {lon_min_deg: -134.902267, lat_min_deg: 27.1601502, lon_max_deg: -134.8777085, lat_max_deg: 27.1785175}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.7
    points:
    - [-134.8878817, 27.1706543]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 600.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -134.8826099, lat_deg: 27.1724407, height_m: 16.4, yaw_deg: 339.3, pitch_deg: 4.2,
  fx_px: 1166.4, fy_px: 1166.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -134.8815077, lat_deg: 27.1740507, height_m: 24.6, yaw_deg: 326.9, pitch_deg: 2.0,
  fx_px: 601.2, fy_px: 601.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -134.8904918, lat_deg: 27.1706007, height_m: 6.3}
