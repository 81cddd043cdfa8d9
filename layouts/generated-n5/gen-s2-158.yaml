# Generated site 158 (seed 2): estuary harbour, coast facing 277 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-158
description: 'Generated site 158 (seed 2): estuary harbour, coast facing 277 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 73.9904009, lat_deg: -34.5984405}
land_file: gen-s2-158_land.geojson
domain: {lon_min_deg: 73.9773224, lat_min_deg: -34.6055512, lon_max_deg: 74.0034773, lat_max_deg: -34.5913283}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 198.7
    points:
    - [73.9920024, -34.6007513]
    - [74.0460231, -34.6065371]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 73.9951162, lat_deg: -34.5949313, height_m: 30.5, yaw_deg: 291.0, pitch_deg: 6.9,
  fx_px: 1683.9, fy_px: 1683.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 73.9947575, lat_deg: -34.5981331, height_m: 29.3, yaw_deg: 263.2, pitch_deg: 1.6,
  fx_px: 1354.5, fy_px: 1354.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 73.9948928, lat_deg: -34.5983436, height_m: 20.7, yaw_deg: 251.5, pitch_deg: 4.2,
  fx_px: 1410.3, fy_px: 1410.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 73.9920753, lat_deg: -34.6018975, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: 73.9924268, lat_deg: -34.5996584, height_m: 4.6}
