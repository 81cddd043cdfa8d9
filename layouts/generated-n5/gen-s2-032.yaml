# Generated site 32 (seed 2): estuary harbour, coast facing 274 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-032
description: 'Generated site 32 (seed 2): estuary harbour, coast facing 274 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 68.7034816, lat_deg: 36.6977926}
land_file: gen-s2-032_land.geojson
domain: {lon_min_deg: 68.6897736, lat_min_deg: 36.6900558, lon_max_deg: 68.7171924, lat_max_deg: 36.7055279}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 155.5
    points:
    - [68.7068854, 36.6999868]
    - [68.7637231, 36.6964445]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 68.7079332, lat_deg: 36.6938816, height_m: 15.6, yaw_deg: 277.2, pitch_deg: 4.5,
  fx_px: 562.9, fy_px: 562.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 68.7082244, lat_deg: 36.6971756, height_m: 16.0, yaw_deg: 307.7, pitch_deg: 6.1,
  fx_px: 694.2, fy_px: 694.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 68.708357, lat_deg: 36.6982569, height_m: 23.1, yaw_deg: 261.3, pitch_deg: 5.0,
  fx_px: 1351.3, fy_px: 1351.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 68.7070718, lat_deg: 36.6992364, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 68.7108002, lat_deg: 36.7005616, height_m: 6.1}
