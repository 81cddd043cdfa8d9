# Generated site 101 (seed 2): estuary harbour, coast facing 47 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-101
description: 'Generated site 101 (seed 2): estuary harbour, coast facing 47 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -56.9557003, lat_deg: 5.3919232}
land_file: gen-s2-101_land.geojson
domain: {lon_min_deg: -56.9657536, lat_min_deg: 5.3854392, lon_max_deg: -56.9456468, lat_max_deg: 5.3984071}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.0
    points:
    - [-56.9576598, 5.3937875]
    - [-56.989089, 5.364173]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -56.9578492, lat_deg: 5.3889421, height_m: 17.5, yaw_deg: 80.1, pitch_deg: 6.3,
  fx_px: 1298.3, fy_px: 1298.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -56.9556154, lat_deg: 5.3861431, height_m: 29.3, yaw_deg: 53.4, pitch_deg: 6.3,
  fx_px: 560.4, fy_px: 560.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -56.9579985, lat_deg: 5.3889704, height_m: 19.1, yaw_deg: 50.7, pitch_deg: 1.8,
  fx_px: 1974.4, fy_px: 1974.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -56.9570749, lat_deg: 5.3928603, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -56.9599801, lat_deg: 5.3900004, height_m: 6.2}
