# Generated site 53 (seed 2): basin harbour, coast facing 220 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-053
description: 'Generated site 53 (seed 2): basin harbour, coast facing 220 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 41.0717304, lat_deg: -40.3987799}
land_file: gen-s2-053_land.geojson
domain: {lon_min_deg: 41.0610972, lat_min_deg: -40.4064181, lon_max_deg: 41.0823612, lat_max_deg: -40.3911407}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 304.4
    points:
    - [41.0705634, -40.3955621]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 41.0745127, lat_deg: -40.3955978, height_m: 10.0, yaw_deg: 254.8, pitch_deg: 4.6,
  fx_px: 1611.7, fy_px: 1611.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 41.0695589, lat_deg: -40.3933183, height_m: 26.9, yaw_deg: 220.7, pitch_deg: 7.2,
  fx_px: 2419.9, fy_px: 2419.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 41.0794695, lat_deg: -40.3995836, height_m: 24.8, yaw_deg: 244.9, pitch_deg: 1.8,
  fx_px: 2075.5, fy_px: 2075.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 41.0707313, lat_deg: -40.3979861, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 41.0701478, lat_deg: -40.3976605, height_m: 4.4}
