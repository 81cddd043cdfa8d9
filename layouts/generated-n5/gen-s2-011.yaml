# Generated site 11 (seed 2): estuary harbour, coast facing 8 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-011
description: 'Generated site 11 (seed 2): estuary harbour, coast facing 8 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -102.8174502, lat_deg: -21.8595618}
land_file: gen-s2-011_land.geojson
domain: {lon_min_deg: -102.8263762, lat_min_deg: -21.8674718, lon_max_deg: -102.8085252, lat_max_deg: -21.8516514}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 174.7
    points:
    - [-102.8133657, -21.8588349]
    - [-102.8185383, -21.8950135]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -102.8207468, lat_deg: -21.8607843, height_m: 15.0, yaw_deg: 31.1, pitch_deg: 7.1,
  fx_px: 727.7, fy_px: 727.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -102.8232248, lat_deg: -21.8608441, height_m: 25.3, yaw_deg: 36.7, pitch_deg: 1.4,
  fx_px: 629.4, fy_px: 629.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -102.8123991, lat_deg: -21.8622723, height_m: 33.5, yaw_deg: 352.7, pitch_deg: 5.2,
  fx_px: 2196.5, fy_px: 2196.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -102.8129552, lat_deg: -21.8634528, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: -102.8143786, lat_deg: -21.8589183, height_m: 5.2}
