# Generated site 184 (seed 0): basin harbour, coast facing 352 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-184
description: 'Generated site 184 (seed 0): basin harbour, coast facing 352 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 102.4448183, lat_deg: 40.6151115}
land_file: gen-s0-184_land.geojson
domain: {lon_min_deg: 102.4323422, lat_min_deg: 40.6086337, lon_max_deg: 102.4572968, lat_max_deg: 40.6215879}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 293.9
    points:
    - [102.4458159, 40.615386]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 102.4446964, lat_deg: 40.6137475, height_m: 13.7, yaw_deg: 22.1, pitch_deg: 7.5,
  fx_px: 678.3, fy_px: 678.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 102.4439414, lat_deg: 40.613649, height_m: 20.4, yaw_deg: 9.7, pitch_deg: 3.5,
  fx_px: 500.2, fy_px: 500.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 102.4407807, lat_deg: 40.613245, height_m: 11.5, yaw_deg: 16.9, pitch_deg: 7.7,
  fx_px: 1855.9, fy_px: 1855.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 102.4389749, lat_deg: 40.6131014, height_m: 16.1, yaw_deg: 329.5, pitch_deg: 3.7,
  fx_px: 1171.3, fy_px: 1171.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 102.4433625, lat_deg: 40.6167616, height_m: 4.8}
