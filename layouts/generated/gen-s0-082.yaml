# Generated site 82 (seed 0): estuary harbour, coast facing 354 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-082
description: 'Generated site 82 (seed 0): estuary harbour, coast facing 354 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -29.1938711, lat_deg: 28.3199843}
land_file: gen-s0-082_land.geojson
domain: {lon_min_deg: -29.203239, lat_min_deg: 28.3115297, lon_max_deg: -29.1845017, lat_max_deg: 28.3284383}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 148.4
    points:
    - [-29.1947756, 28.3210167]
    - [-29.1907025, 28.2851721]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -29.1978109, lat_deg: 28.3182851, height_m: 16.6, yaw_deg: 24.5, pitch_deg: 4.1,
  fx_px: 504.5, fy_px: 504.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -29.1889257, lat_deg: 28.3194068, height_m: 13.5, yaw_deg: 359.5, pitch_deg: 3.3,
  fx_px: 651.5, fy_px: 651.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -29.1959605, lat_deg: 28.3185201, height_m: 12.8, yaw_deg: 28.1, pitch_deg: 5.3,
  fx_px: 2356.1, fy_px: 2356.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -29.1985314, lat_deg: 28.3182898, height_m: 34.6, yaw_deg: 20.0, pitch_deg: 4.9,
  fx_px: 1430.1, fy_px: 1430.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -29.1935268, lat_deg: 28.3175483, height_m: 6.1}
