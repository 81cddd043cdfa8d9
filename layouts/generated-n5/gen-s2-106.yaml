# Generated site 106 (seed 2): open harbour, coast facing 108 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-106
description: 'Generated site 106 (seed 2): open harbour, coast facing 108 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -125.3019043, lat_deg: 21.2880215}
land_file: gen-s2-106_land.geojson
domain: {lon_min_deg: -125.3121495, lat_min_deg: 21.2781235, lon_max_deg: -125.2916577, lat_max_deg: 21.2979189}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 248.2
    points:
    - [-125.305488, 21.2882128]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -125.3085347, lat_deg: 21.2829416, height_m: 15.5, yaw_deg: 87.9, pitch_deg: 1.2,
  fx_px: 1304.4, fy_px: 1304.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -125.3061301, lat_deg: 21.2891254, height_m: 26.8, yaw_deg: 109.7, pitch_deg: 6.8,
  fx_px: 2263.2, fy_px: 2263.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -125.3037146, lat_deg: 21.293931, height_m: 19.6, yaw_deg: 124.6, pitch_deg: 5.5,
  fx_px: 1531.4, fy_px: 1531.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -125.304615, lat_deg: 21.2879474, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: -125.3063017, lat_deg: 21.2890299, height_m: 7.4}
