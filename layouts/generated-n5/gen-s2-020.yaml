# Generated site 20 (seed 2): basin harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-020
description: 'Generated site 20 (seed 2): basin harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 179.7959713, lat_deg: 24.4464555}
land_file: gen-s2-020_land.geojson
domain: {lon_min_deg: 179.7849042, lat_min_deg: 24.437903, lon_max_deg: 179.80704, lat_max_deg: 24.4550071}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 251.1
    points:
    - [179.7974387, 24.4487836]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 179.7979854, lat_deg: 24.4500119, height_m: 17.5, yaw_deg: 209.2, pitch_deg: 4.2,
  fx_px: 1298.0, fy_px: 1298.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 179.7895834, lat_deg: 24.4489673, height_m: 28.3, yaw_deg: 174.4, pitch_deg: 1.1,
  fx_px: 1287.6, fy_px: 1287.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 179.7889005, lat_deg: 24.4487928, height_m: 10.2, yaw_deg: 175.5, pitch_deg: 1.1,
  fx_px: 1806.3, fy_px: 1806.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 179.7988666, lat_deg: 24.4473168, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: 179.7980668, lat_deg: 24.4472487, height_m: 7.8}
