# Generated site 192 (seed 2): open harbour, coast facing 261 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-192
description: 'Generated site 192 (seed 2): open harbour, coast facing 261 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -177.9553433, lat_deg: -35.7467417}
land_file: gen-s2-192_land.geojson
domain: {lon_min_deg: -177.9657282, lat_min_deg: -35.7560288, lon_max_deg: -177.9449608, lat_max_deg: -35.7374537}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 269.1
    points:
    - [-177.952964, -35.7431283]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -177.9517549, lat_deg: -35.7425134, height_m: 17.1, yaw_deg: 245.4, pitch_deg: 4.0,
  fx_px: 507.9, fy_px: 507.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -177.9510723, lat_deg: -35.7446139, height_m: 33.7, yaw_deg: 248.3, pitch_deg: 2.7,
  fx_px: 1930.5, fy_px: 1930.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -177.9522797, lat_deg: -35.7404932, height_m: 15.1, yaw_deg: 238.0, pitch_deg: 3.8,
  fx_px: 1989.0, fy_px: 1989.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -177.9542307, lat_deg: -35.743296, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -177.9514491, lat_deg: -35.7434756, height_m: 4.7}
