# Generated site 135 (seed 2): open harbour, coast facing 191 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-135
description: 'Generated site 135 (seed 2): open harbour, coast facing 191 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 173.2818835, lat_deg: -11.2725362}
land_file: gen-s2-135_land.geojson
domain: {lon_min_deg: 173.2713077, lat_min_deg: -11.2794672, lon_max_deg: 173.2924587, lat_max_deg: -11.2656049}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 235.2
    points:
    - [173.2828495, -11.271614]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 173.2850306, lat_deg: -11.2709544, height_m: 14.6, yaw_deg: 223.6, pitch_deg: 2.8,
  fx_px: 2355.1, fy_px: 2355.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 173.2833049, lat_deg: -11.2708128, height_m: 16.5, yaw_deg: 222.4, pitch_deg: 7.7,
  fx_px: 2079.0, fy_px: 2079.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 173.2801171, lat_deg: -11.2700563, height_m: 14.9, yaw_deg: 201.6, pitch_deg: 6.1,
  fx_px: 1478.8, fy_px: 1478.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 173.2827044, lat_deg: -11.2723431, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 173.2835568, lat_deg: -11.2708741, height_m: 4.9}
