# Generated site 40 (seed 2): estuary harbour, coast facing 212 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-040
description: 'Generated site 40 (seed 2): estuary harbour, coast facing 212 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -5.9398705, lat_deg: 20.8057837}
land_file: gen-s2-040_land.geojson
domain: {lon_min_deg: -5.9509248, lat_min_deg: 20.7971729, lon_max_deg: -5.9288151, lat_max_deg: 20.8143936}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.9
    points:
    - [-5.9397763, 20.8062098]
    - [-5.9149453, 20.8442038]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -5.9442208, lat_deg: 20.8127118, height_m: 11.3, yaw_deg: 195.7, pitch_deg: 6.6,
  fx_px: 1821.2, fy_px: 1821.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -5.9332906, lat_deg: 20.806093, height_m: 28.8, yaw_deg: 194.2, pitch_deg: 4.8,
  fx_px: 2507.8, fy_px: 2507.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -5.9439323, lat_deg: 20.812494, height_m: 28.4, yaw_deg: 194.7, pitch_deg: 6.4,
  fx_px: 1886.8, fy_px: 1886.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -5.9390217, lat_deg: 20.8060177, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: -5.9402995, lat_deg: 20.8067559, height_m: 4.4}
