# Generated site 30 (seed 0): open harbour, coast facing 139 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-030
description: 'Generated site 30 (seed 0): open harbour, coast facing 139 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 100.5522295, lat_deg: -18.5664222}
land_file: gen-s0-030_land.geojson
domain: {lon_min_deg: 100.5409835, lat_min_deg: -18.5756086, lon_max_deg: 100.5634743, lat_max_deg: -18.557235}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 247.0
    points:
    - [100.5522969, -18.56276]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 100.5508173, lat_deg: -18.5624102, height_m: 10.8, yaw_deg: 104.8, pitch_deg: 6.3,
  fx_px: 486.9, fy_px: 486.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 100.5540008, lat_deg: -18.5605661, height_m: 13.1, yaw_deg: 118.1, pitch_deg: 4.7,
  fx_px: 505.9, fy_px: 505.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 100.5520687, lat_deg: -18.5616734, height_m: 4.5}
