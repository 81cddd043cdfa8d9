# Generated site 52 (seed 0): estuary harbour, coast facing 52 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-052
description: 'Generated site 52 (seed 0): estuary harbour, coast facing 52 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -108.2726223, lat_deg: -18.5636909}
land_file: gen-s0-052_land.geojson
domain: {lon_min_deg: -108.2839859, lat_min_deg: -18.5706524, lon_max_deg: -108.2612596, lat_max_deg: -18.5567288}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 195.6
    points:
    - [-108.2723184, -18.5659014]
    - [-108.3110592, -18.5942656]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -108.2797011, lat_deg: -18.5613316, height_m: 33.8, yaw_deg: 60.3, pitch_deg: 3.0,
  fx_px: 519.1, fy_px: 519.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -108.2797827, lat_deg: -18.5612801, height_m: 22.6, yaw_deg: 23.5, pitch_deg: 5.9,
  fx_px: 2257.5, fy_px: 2257.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -108.27411, lat_deg: -18.5693299, height_m: 10.9, yaw_deg: 62.2, pitch_deg: 4.1,
  fx_px: 1210.6, fy_px: 1210.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -108.2762867, lat_deg: -18.5656774, height_m: 12.7, yaw_deg: 28.3, pitch_deg: 7.4,
  fx_px: 669.1, fy_px: 669.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -108.2800306, lat_deg: -18.5611588, height_m: 33.6, yaw_deg: 51.2, pitch_deg: 7.5,
  fx_px: 1261.8, fy_px: 1261.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -108.2753762, lat_deg: -18.569629, height_m: 7.5}
