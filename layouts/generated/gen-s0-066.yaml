# Generated site 66 (seed 0): open harbour, coast facing 64 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-066
description: 'Generated site 66 (seed 0): open harbour, coast facing 64 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 34.7626156, lat_deg: -9.4425865}
land_file: gen-s0-066_land.geojson
domain: {lon_min_deg: 34.7526382, lat_min_deg: -9.452138, lon_max_deg: 34.7725924, lat_max_deg: -9.4330347}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.6
    points:
    - [34.75783, -9.4403162]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 34.7572876, lat_deg: -9.4429379, height_m: 18.5, yaw_deg: 75.0, pitch_deg: 6.7,
  fx_px: 2020.4, fy_px: 2020.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 34.7564428, lat_deg: -9.4401095, height_m: 16.1, yaw_deg: 58.3, pitch_deg: 4.5,
  fx_px: 1963.3, fy_px: 1963.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 34.7588008, lat_deg: -9.4398462, height_m: 5.2}
