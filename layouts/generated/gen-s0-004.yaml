# Generated site 4 (seed 0): estuary harbour, coast facing 79 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-004
description: 'Generated site 4 (seed 0): estuary harbour, coast facing 79 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -97.7066382, lat_deg: -10.7224085}
land_file: gen-s0-004_land.geojson
domain: {lon_min_deg: -97.7164994, lat_min_deg: -10.7315259, lon_max_deg: -97.6967775, lat_max_deg: -10.7132908}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 191.8
    points:
    - [-97.7056823, -10.7215416]
    - [-97.7476247, -10.7295636]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -97.7076877, lat_deg: -10.7279513, height_m: 31.0, yaw_deg: 57.1, pitch_deg: 6.6,
  fx_px: 618.9, fy_px: 618.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -97.7086406, lat_deg: -10.7231456, height_m: 28.9, yaw_deg: 79.4, pitch_deg: 6.9,
  fx_px: 1405.5, fy_px: 1405.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -97.7079119, lat_deg: -10.7251424, height_m: 21.2, yaw_deg: 52.2, pitch_deg: 4.9,
  fx_px: 507.7, fy_px: 507.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -97.7072313, lat_deg: -10.7293469, height_m: 21.1, yaw_deg: 106.5, pitch_deg: 4.6,
  fx_px: 2628.7, fy_px: 2628.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -97.7078902, lat_deg: -10.7251629, height_m: 8.4, yaw_deg: 65.6, pitch_deg: 6.0,
  fx_px: 2213.9, fy_px: 2213.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -97.7104584, lat_deg: -10.716973, height_m: 8.3, yaw_deg: 99.7, pitch_deg: 5.9,
  fx_px: 1993.1, fy_px: 1993.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -97.7100241, lat_deg: -10.7235399, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -97.7056835, lat_deg: -10.7226304, height_m: 5.0}
