# Generated site 108 (seed 2): estuary harbour, coast facing 342 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-108
description: 'Generated site 108 (seed 2): estuary harbour, coast facing 342 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 155.3733143, lat_deg: -30.7461857}
land_file: gen-s2-108_land.geojson
domain: {lon_min_deg: 155.36236, lat_min_deg: -30.7553192, lon_max_deg: 155.3842665, lat_max_deg: -30.7370512}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 175.5
    points:
    - [155.3788826, -30.7466918]
    - [155.3928818, -30.7846892]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 155.377055, lat_deg: -30.7496958, height_m: 20.1, yaw_deg: 314.8, pitch_deg: 5.2,
  fx_px: 2541.7, fy_px: 2541.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 155.381056, lat_deg: -30.7485216, height_m: 16.0, yaw_deg: 2.1, pitch_deg: 2.3,
  fx_px: 1415.0, fy_px: 1415.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 155.3819896, lat_deg: -30.7484809, height_m: 8.7, yaw_deg: 14.2, pitch_deg: 1.3,
  fx_px: 1550.2, fy_px: 1550.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 155.3779466, lat_deg: -30.7471666, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 155.3799642, lat_deg: -30.7466124, height_m: 5.4}
