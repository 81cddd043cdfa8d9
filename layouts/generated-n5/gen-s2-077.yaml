# Generated site 77 (seed 2): open harbour, coast facing 48 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-077
description: 'Generated site 77 (seed 2): open harbour, coast facing 48 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -40.6085133, lat_deg: -22.0166895}
land_file: gen-s2-077_land.geojson
domain: {lon_min_deg: -40.6196473, lat_min_deg: -22.0263358, lon_max_deg: -40.5973808, lat_max_deg: -22.0070425}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.8
    points:
    - [-40.6123639, -22.0176167]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -40.6108216, lat_deg: -22.0210657, height_m: 23.2, yaw_deg: 41.0, pitch_deg: 5.4,
  fx_px: 640.4, fy_px: 640.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -40.6062156, lat_deg: -22.0260726, height_m: 33.8, yaw_deg: 37.0, pitch_deg: 5.1,
  fx_px: 1854.5, fy_px: 1854.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -40.6078373, lat_deg: -22.0238278, height_m: 20.6, yaw_deg: 21.5, pitch_deg: 6.7,
  fx_px: 1205.5, fy_px: 1205.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -40.6147832, lat_deg: -22.0168859, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -40.6115046, lat_deg: -22.0169032, height_m: 4.0}
