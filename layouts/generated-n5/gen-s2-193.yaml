# Generated site 193 (seed 2): estuary harbour, coast facing 109 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-193
description: 'Generated site 193 (seed 2): estuary harbour, coast facing 109 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 105.8759857, lat_deg: 42.8578482}
land_file: gen-s2-193_land.geojson
domain: {lon_min_deg: 105.8640555, lat_min_deg: 42.8486306, lon_max_deg: 105.8879195, lat_max_deg: 42.8670645}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 194.5
    points:
    - [105.8779496, 42.8615963]
    - [105.8264911, 42.8747445]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 105.8722455, lat_deg: 42.8597331, height_m: 34.3, yaw_deg: 101.0, pitch_deg: 3.6,
  fx_px: 1161.4, fy_px: 1161.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 105.8688811, lat_deg: 42.8530208, height_m: 29.2, yaw_deg: 109.7, pitch_deg: 1.4,
  fx_px: 649.7, fy_px: 649.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 105.8713444, lat_deg: 42.8576202, height_m: 24.1, yaw_deg: 118.1, pitch_deg: 2.7,
  fx_px: 1287.9, fy_px: 1287.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 105.8715836, lat_deg: 42.86199, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: 105.8771939, lat_deg: 42.8606279, height_m: 6.6}
