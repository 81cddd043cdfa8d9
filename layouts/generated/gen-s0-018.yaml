# Generated site 18 (seed 0): basin harbour, coast facing 152 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-018
description: 'Generated site 18 (seed 0): basin harbour, coast facing 152 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -108.3082041, lat_deg: -6.7482908}
land_file: gen-s0-018_land.geojson
domain: {lon_min_deg: -108.3173454, lat_min_deg: -6.756089, lon_max_deg: -108.2990631, lat_max_deg: -6.7404924}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 236.0
    points:
    - [-108.3067823, -6.7456166]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -108.3135293, lat_deg: -6.7480352, height_m: 22.8, yaw_deg: 152.8, pitch_deg: 1.8,
  fx_px: 1485.3, fy_px: 1485.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -108.3149279, lat_deg: -6.7489753, height_m: 31.5, yaw_deg: 131.0, pitch_deg: 6.0,
  fx_px: 2316.2, fy_px: 2316.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -108.3144097, lat_deg: -6.7484842, height_m: 32.6, yaw_deg: 150.0, pitch_deg: 4.7,
  fx_px: 2204.7, fy_px: 2204.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -108.310176, lat_deg: -6.7462772, height_m: 10.9, yaw_deg: 133.4, pitch_deg: 3.0,
  fx_px: 562.6, fy_px: 562.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -108.3090283, lat_deg: -6.7455669, height_m: 14.1, yaw_deg: 120.5, pitch_deg: 4.0,
  fx_px: 2360.8, fy_px: 2360.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -108.3049648, lat_deg: -6.7435395, height_m: 9.8, yaw_deg: 167.2, pitch_deg: 7.1,
  fx_px: 1987.9, fy_px: 1987.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -108.3050535, lat_deg: -6.7461294, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: -108.3054156, lat_deg: -6.7463629, height_m: 7.8}
