# Generated site 49 (seed 0): open harbour, coast facing 123 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-049
description: 'Generated site 49 (seed 0): open harbour, coast facing 123 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 41.7171256, lat_deg: 51.2881653}
land_file: gen-s0-049_land.geojson
domain: {lon_min_deg: 41.7021163, lat_min_deg: 51.2786656, lon_max_deg: 41.732141, lat_max_deg: 51.297663}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 233.6
    points:
    - [41.7116016, 51.2891871]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 41.7175451, lat_deg: 51.2968172, height_m: 33.4, yaw_deg: 92.4, pitch_deg: 1.2,
  fx_px: 1258.3, fy_px: 1258.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 41.7108091, lat_deg: 51.2901649, height_m: 12.2, yaw_deg: 142.6, pitch_deg: 5.7,
  fx_px: 2494.9, fy_px: 2494.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 41.70467, lat_deg: 51.2846681, height_m: 31.0, yaw_deg: 154.2, pitch_deg: 4.9,
  fx_px: 1757.8, fy_px: 1757.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 41.7035734, lat_deg: 51.284086, height_m: 8.6, yaw_deg: 100.2, pitch_deg: 2.0,
  fx_px: 1617.3, fy_px: 1617.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 41.7088242, lat_deg: 51.287762, height_m: 5.7}
