# Generated site 138 (seed 2): open harbour, coast facing 295 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-138
description: 'Generated site 138 (seed 2): open harbour, coast facing 295 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 121.575463, lat_deg: 52.18266}
land_file: gen-s2-138_land.geojson
domain: {lon_min_deg: 121.5580412, lat_min_deg: 52.1754478, lon_max_deg: 121.5928905, lat_max_deg: 52.1898696}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 244.7
    points:
    - [121.5791521, 52.1833781]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 121.578299, lat_deg: 52.1777188, height_m: 27.9, yaw_deg: 321.0, pitch_deg: 4.6,
  fx_px: 604.8, fy_px: 604.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 121.5789263, lat_deg: 52.1793861, height_m: 13.3, yaw_deg: 296.4, pitch_deg: 2.5,
  fx_px: 727.0, fy_px: 727.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 121.5787939, lat_deg: 52.1782516, height_m: 28.7, yaw_deg: 297.4, pitch_deg: 5.5,
  fx_px: 589.9, fy_px: 589.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 121.5779368, lat_deg: 52.183726, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: 121.5801694, lat_deg: 52.182492, height_m: 6.8}
