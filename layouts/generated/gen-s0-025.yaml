# Generated site 25 (seed 0): basin harbour, coast facing 325 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-025
description: 'Generated site 25 (seed 0): basin harbour, coast facing 325 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -56.8504233, lat_deg: 46.3391837}
land_file: gen-s0-025_land.geojson
domain: {lon_min_deg: -56.8621359, lat_min_deg: 46.3323496, lon_max_deg: -56.8387078, lat_max_deg: 46.3460165}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.3
    points:
    - [-56.8475698, 46.3397684]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -56.8491505, lat_deg: 46.3378073, height_m: 22.4, yaw_deg: 304.4, pitch_deg: 1.1,
  fx_px: 2414.3, fy_px: 2414.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -56.8522732, lat_deg: 46.3366355, height_m: 22.0, yaw_deg: 356.6, pitch_deg: 7.2,
  fx_px: 2497.2, fy_px: 2497.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -56.8466046, lat_deg: 46.3389054, height_m: 34.8, yaw_deg: 298.6, pitch_deg: 1.0,
  fx_px: 508.6, fy_px: 508.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -56.8538405, lat_deg: 46.3355926, height_m: 27.0, yaw_deg: 338.0, pitch_deg: 2.4,
  fx_px: 1986.7, fy_px: 1986.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -56.8503583, lat_deg: 46.3400678, height_m: 7.0}
