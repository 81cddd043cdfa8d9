# Generated site 29 (seed 2): basin harbour, coast facing 264 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-029
description: 'Generated site 29 (seed 2): basin harbour, coast facing 264 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 35.1789553, lat_deg: -58.0895859}
land_file: gen-s2-029_land.geojson
domain: {lon_min_deg: 35.1569589, lat_min_deg: -58.0979314, lon_max_deg: 35.2009415, lat_max_deg: -58.0812365}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 319.2
    points:
    - [35.1784998, -58.0864129]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 35.1822033, lat_deg: -58.0911732, height_m: 23.8, yaw_deg: 236.0, pitch_deg: 5.3,
  fx_px: 1695.9, fy_px: 1695.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 35.1823689, lat_deg: -58.0880477, height_m: 30.9, yaw_deg: 233.6, pitch_deg: 5.4,
  fx_px: 466.3, fy_px: 466.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 35.1807932, lat_deg: -58.0853328, height_m: 19.1, yaw_deg: 270.4, pitch_deg: 6.3,
  fx_px: 488.5, fy_px: 488.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 35.1760547, lat_deg: -58.0885614, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: 35.1758515, lat_deg: -58.0878989, height_m: 7.4}
