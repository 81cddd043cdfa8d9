# Generated site 144 (seed 0): basin harbour, coast facing 251 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-144
description: 'Generated site 144 (seed 0): basin harbour, coast facing 251 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 8.2947921, lat_deg: -9.3940052}
land_file: gen-s0-144_land.geojson
domain: {lon_min_deg: 8.2853733, lat_min_deg: -9.4023664, lon_max_deg: 8.3042106, lat_max_deg: -9.3856437}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.5
    points:
    - [8.2959136, -9.3942548]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 8.2976658, lat_deg: -9.3940708, height_m: 29.1, yaw_deg: 272.0, pitch_deg: 1.6,
  fx_px: 2405.5, fy_px: 2405.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 8.2987841, lat_deg: -9.3972288, height_m: 17.3, yaw_deg: 278.4, pitch_deg: 3.9,
  fx_px: 1201.6, fy_px: 1201.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 8.2968209, lat_deg: -9.3919562, height_m: 31.0, yaw_deg: 226.0, pitch_deg: 7.4,
  fx_px: 1638.8, fy_px: 1638.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 8.2959085, lat_deg: -9.3894859, height_m: 19.7, yaw_deg: 274.5, pitch_deg: 4.0,
  fx_px: 489.5, fy_px: 489.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 8.2993054, lat_deg: -9.3987934, height_m: 13.3, yaw_deg: 262.7, pitch_deg: 6.2,
  fx_px: 2143.9, fy_px: 2143.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 8.294557, lat_deg: -9.3958483, height_m: 7.7}
