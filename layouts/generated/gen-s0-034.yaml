# Generated site 34 (seed 0): estuary harbour, coast facing 324 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-034
description: 'Generated site 34 (seed 0): estuary harbour, coast facing 324 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -47.5706409, lat_deg: -21.3106654}
land_file: gen-s0-034_land.geojson
domain: {lon_min_deg: -47.5795133, lat_min_deg: -21.317683, lon_max_deg: -47.5617693, lat_max_deg: -21.3036472}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 198.3
    points:
    - [-47.5691296, -21.309501]
    - [-47.5465501, -21.338609]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -47.5719646, lat_deg: -21.316413, height_m: 34.7, yaw_deg: 313.9, pitch_deg: 1.7,
  fx_px: 1242.1, fy_px: 1242.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -47.5706115, lat_deg: -21.314623, height_m: 21.6, yaw_deg: 308.1, pitch_deg: 2.4,
  fx_px: 1819.3, fy_px: 1819.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -47.5659453, lat_deg: -21.3111143, height_m: 22.7, yaw_deg: 353.3, pitch_deg: 2.3,
  fx_px: 753.8, fy_px: 753.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -47.5631687, lat_deg: -21.3094533, height_m: 17.5, yaw_deg: 326.0, pitch_deg: 1.3,
  fx_px: 1658.5, fy_px: 1658.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -47.5680352, lat_deg: -21.3090125, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -47.565528, lat_deg: -21.3120973, height_m: 5.5}
