# Generated site 69 (seed 2): open harbour, coast facing 212 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-069
description: 'Generated site 69 (seed 2): open harbour, coast facing 212 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -51.3836106, lat_deg: -39.963086}
land_file: gen-s2-069_land.geojson
domain: {lon_min_deg: -51.3985244, lat_min_deg: -39.9723488, lon_max_deg: -51.3687008, lat_max_deg: -39.9538212}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 251.0
    points:
    - [-51.3836713, -39.9596204]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -51.3844524, lat_deg: -39.9579479, height_m: 23.1, yaw_deg: 235.6, pitch_deg: 4.0,
  fx_px: 591.4, fy_px: 591.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -51.3805398, lat_deg: -39.9603072, height_m: 22.7, yaw_deg: 217.1, pitch_deg: 2.1,
  fx_px: 1181.9, fy_px: 1181.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -51.3904054, lat_deg: -39.9560292, height_m: 21.1, yaw_deg: 186.4, pitch_deg: 7.9,
  fx_px: 739.2, fy_px: 739.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -51.3823882, lat_deg: -39.9590573, height_m: 7.6}
- {type: lidar, name: lidar_2, lon_deg: -51.3842779, lat_deg: -39.9603698, height_m: 7.8}
