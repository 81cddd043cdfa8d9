# Generated site 159 (seed 2): estuary harbour, coast facing 219 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-159
description: 'Generated site 159 (seed 2): estuary harbour, coast facing 219 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -15.9450607, lat_deg: 45.1239101}
land_file: gen-s2-159_land.geojson
domain: {lon_min_deg: -15.9605976, lat_min_deg: 45.1158445, lon_max_deg: -15.9295195, lat_max_deg: 45.1319736}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 178.0
    points:
    - [-15.9448948, 45.1281572]
    - [-15.9042843, 45.164251]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -15.9349085, lat_deg: 45.125296, height_m: 19.8, yaw_deg: 248.8, pitch_deg: 5.0,
  fx_px: 1222.2, fy_px: 1222.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -15.9413428, lat_deg: 45.1284799, height_m: 9.8, yaw_deg: 227.8, pitch_deg: 1.3,
  fx_px: 2017.7, fy_px: 2017.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -15.9466424, lat_deg: 45.1317334, height_m: 13.1, yaw_deg: 225.0, pitch_deg: 3.2,
  fx_px: 569.0, fy_px: 569.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -15.9429535, lat_deg: 45.1315166, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: -15.9436799, lat_deg: 45.1277373, height_m: 4.2}
