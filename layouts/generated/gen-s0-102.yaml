# Generated site 102 (seed 0): basin harbour, coast facing 213 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-102
description: 'Generated site 102 (seed 0): basin harbour, coast facing 213 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -90.4126506, lat_deg: 1.7553502}
land_file: gen-s0-102_land.geojson
domain: {lon_min_deg: -90.4230916, lat_min_deg: 1.7473188, lon_max_deg: -90.4022096, lat_max_deg: 1.7633816}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 302.7
    points:
    - [-90.4092935, 1.7536155]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -90.4136634, lat_deg: 1.7595271, height_m: 22.2, yaw_deg: 228.6, pitch_deg: 5.5,
  fx_px: 574.5, fy_px: 574.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -90.4128947, lat_deg: 1.7587681, height_m: 12.9, yaw_deg: 223.8, pitch_deg: 5.1,
  fx_px: 626.3, fy_px: 626.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -90.409765, lat_deg: 1.7557639, height_m: 22.3, yaw_deg: 182.1, pitch_deg: 1.2,
  fx_px: 2009.9, fy_px: 2009.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -90.4089772, lat_deg: 1.7512042, height_m: 6.1}
