# Generated site 191 (seed 2): basin harbour, coast facing 293 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-191
description: 'Generated site 191 (seed 2): basin harbour, coast facing 293 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -153.0058814, lat_deg: -58.7939449}
land_file: gen-s2-191_land.geojson
domain: {lon_min_deg: -153.0261008, lat_min_deg: -58.8009181, lon_max_deg: -152.9856701, lat_max_deg: -58.7869686}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 266.4
    points:
    - [-153.0053166, -58.7975448]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -152.9983706, lat_deg: -58.793666, height_m: 17.8, yaw_deg: 259.9, pitch_deg: 3.9,
  fx_px: 1694.6, fy_px: 1694.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -152.9983765, lat_deg: -58.7937161, height_m: 15.0, yaw_deg: 312.6, pitch_deg: 5.1,
  fx_px: 1926.5, fy_px: 1926.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -152.9964617, lat_deg: -58.790665, height_m: 14.9, yaw_deg: 308.3, pitch_deg: 2.1,
  fx_px: 607.2, fy_px: 607.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -153.0091427, lat_deg: -58.7981841, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: -153.0087222, lat_deg: -58.7975752, height_m: 7.5}
