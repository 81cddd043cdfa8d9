# Generated site 191 (seed 0): basin harbour, coast facing 13 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-191
description: 'Generated site 191 (seed 0): basin harbour, coast facing 13 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -129.7180288, lat_deg: 4.1737363}
land_file: gen-s0-191_land.geojson
domain: {lon_min_deg: -129.7290703, lat_min_deg: 4.1668801, lon_max_deg: -129.706987, lat_max_deg: 4.1805924}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 314.5
    points:
    - [-129.7202391, 4.1747673]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -129.7179227, lat_deg: 4.1727669, height_m: 10.8, yaw_deg: 341.2, pitch_deg: 6.4,
  fx_px: 1204.9, fy_px: 1204.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -129.7187714, lat_deg: 4.1729577, height_m: 27.7, yaw_deg: 47.5, pitch_deg: 1.1,
  fx_px: 1708.3, fy_px: 1708.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -129.7164044, lat_deg: 4.1722459, height_m: 10.3, yaw_deg: 349.8, pitch_deg: 1.8,
  fx_px: 1252.4, fy_px: 1252.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -129.7166603, lat_deg: 4.1723291, height_m: 34.7, yaw_deg: 40.3, pitch_deg: 7.1,
  fx_px: 1651.2, fy_px: 1651.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -129.7204872, lat_deg: 4.1730065, height_m: 30.2, yaw_deg: 22.6, pitch_deg: 7.5,
  fx_px: 599.8, fy_px: 599.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -129.7167538, lat_deg: 4.1723364, height_m: 11.7, yaw_deg: 349.8, pitch_deg: 5.9,
  fx_px: 2272.1, fy_px: 2272.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -129.7206401, lat_deg: 4.1769302, height_m: 6.1}
- {type: lidar, name: lidar_2, lon_deg: -129.7213539, lat_deg: 4.1770544, height_m: 7.5}
