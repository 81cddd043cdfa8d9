# Generated site 56 (seed 0): open harbour, coast facing 61 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-056
description: 'Generated site 56 (seed 0): open harbour, coast facing 61 deg, 4 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 0.9351408, lat_deg: -59.9553829}
land_file: gen-s0-056_land.geojson
domain: {lon_min_deg: 0.9148625, lat_min_deg: -59.9626573, lon_max_deg: 0.9554101, lat_max_deg: -59.9481054}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 254.7
    points:
    - [0.9258844, -59.9542166]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 0.9250073, lat_deg: -59.9550901, height_m: 26.6, yaw_deg: 72.9, pitch_deg: 6.0,
  fx_px: 1296.8, fy_px: 1296.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 0.9317044, lat_deg: -59.9608073, height_m: 17.7, yaw_deg: 44.5, pitch_deg: 6.3,
  fx_px: 2492.8, fy_px: 2492.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 0.9236423, lat_deg: -59.9538706, height_m: 34.3, yaw_deg: 53.0, pitch_deg: 7.6,
  fx_px: 1273.2, fy_px: 1273.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 0.9238812, lat_deg: -59.9547677, height_m: 19.8, yaw_deg: 70.0, pitch_deg: 3.2,
  fx_px: 1171.6, fy_px: 1171.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 0.9274754, lat_deg: -59.9537741, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 0.9235693, lat_deg: -59.9542446, height_m: 5.8}
