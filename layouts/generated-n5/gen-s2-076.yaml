# Generated site 76 (seed 2): basin harbour, coast facing 58 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-076
description: 'Generated site 76 (seed 2): basin harbour, coast facing 58 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -127.1602713, lat_deg: -59.0518716}
land_file: gen-s2-076_land.geojson
domain: {lon_min_deg: -127.178476, lat_min_deg: -59.0583798, lon_max_deg: -127.1420734, lat_max_deg: -59.0453609}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 280.6
    points:
    - [-127.1672519, -59.0505005]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -127.1716598, lat_deg: -59.0501058, height_m: 9.7, yaw_deg: 54.8, pitch_deg: 4.3,
  fx_px: 644.2, fy_px: 644.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -127.1663175, lat_deg: -59.0559622, height_m: 14.2, yaw_deg: 38.7, pitch_deg: 3.4,
  fx_px: 2479.7, fy_px: 2479.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -127.1699413, lat_deg: -59.0508488, height_m: 22.4, yaw_deg: 55.9, pitch_deg: 2.6,
  fx_px: 452.1, fy_px: 452.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -127.1664554, lat_deg: -59.0483517, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -127.1659423, lat_deg: -59.0487008, height_m: 7.4}
