# Generated site 120 (seed 2): estuary harbour, coast facing 189 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-120
description: 'Generated site 120 (seed 2): estuary harbour, coast facing 189 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -158.214086, lat_deg: 43.1163439}
land_file: gen-s2-120_land.geojson
domain: {lon_min_deg: -158.2290252, lat_min_deg: 43.1085141, lon_max_deg: -158.199143, lat_max_deg: 43.1241717}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 154.2
    points:
    - [-158.2160855, 43.1161018]
    - [-158.2067037, 43.1609799]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -158.2177197, lat_deg: 43.1178765, height_m: 33.2, yaw_deg: 163.6, pitch_deg: 3.7,
  fx_px: 1792.1, fy_px: 1792.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -158.2194283, lat_deg: 43.1179289, height_m: 14.6, yaw_deg: 157.9, pitch_deg: 7.0,
  fx_px: 2403.5, fy_px: 2403.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -158.2093018, lat_deg: 43.1171031, height_m: 8.4, yaw_deg: 187.5, pitch_deg: 5.5,
  fx_px: 2510.9, fy_px: 2510.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -158.2165564, lat_deg: 43.1191578, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -158.2170179, lat_deg: 43.1164158, height_m: 5.4}
