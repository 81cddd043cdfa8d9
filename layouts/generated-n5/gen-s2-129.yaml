# Generated site 129 (seed 2): open harbour, coast facing 24 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-129
description: 'Generated site 129 (seed 2): open harbour, coast facing 24 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 52.0650891, lat_deg: -40.0627035}
land_file: gen-s2-129_land.geojson
domain: {lon_min_deg: 52.0521525, lat_min_deg: -40.072338, lon_max_deg: 52.0780221, lat_max_deg: -40.0530675}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 259.5
    points:
    - [52.0614686, -40.0652431]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 52.059038, lat_deg: -40.0662159, height_m: 30.8, yaw_deg: 28.8, pitch_deg: 1.4,
  fx_px: 578.2, fy_px: 578.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 52.0700272, lat_deg: -40.0695051, height_m: 14.3, yaw_deg: 11.8, pitch_deg: 2.1,
  fx_px: 485.7, fy_px: 485.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 52.0562835, lat_deg: -40.0652691, height_m: 12.4, yaw_deg: 25.0, pitch_deg: 3.1,
  fx_px: 1652.0, fy_px: 1652.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 52.0619789, lat_deg: -40.064368, height_m: 7.6}
- {type: lidar, name: lidar_2, lon_deg: 52.0602533, lat_deg: -40.0661214, height_m: 7.8}
