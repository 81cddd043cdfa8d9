# Generated site 116 (seed 0): open harbour, coast facing 334 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-116
description: 'Generated site 116 (seed 0): open harbour, coast facing 334 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 158.7542569, lat_deg: -4.0594705}
land_file: gen-s0-116_land.geojson
domain: {lon_min_deg: 158.744764, lat_min_deg: -4.0666335, lon_max_deg: 158.7637495, lat_max_deg: -4.0523073}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 230.3
    points:
    - [158.755814, -4.0592293]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 158.7535558, lat_deg: -4.062414, height_m: 31.0, yaw_deg: 332.7, pitch_deg: 7.9,
  fx_px: 450.4, fy_px: 450.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 158.7525987, lat_deg: -4.0631449, height_m: 28.8, yaw_deg: 328.4, pitch_deg: 6.4,
  fx_px: 665.7, fy_px: 665.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 158.7555043, lat_deg: -4.058603, height_m: 7.5}
