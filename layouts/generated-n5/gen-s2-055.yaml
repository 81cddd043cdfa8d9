# Generated site 55 (seed 2): estuary harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-055
description: 'Generated site 55 (seed 2): estuary harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 172.6053757, lat_deg: 45.6918925}
land_file: gen-s2-055_land.geojson
domain: {lon_min_deg: 172.5915966, lat_min_deg: 45.6846425, lon_max_deg: 172.6191584, lat_max_deg: 45.6991408}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 186.2
    points:
    - [172.6029362, 45.6921099]
    - [172.592553, 45.6513198]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 172.5997457, lat_deg: 45.6900153, height_m: 12.0, yaw_deg: 1.4, pitch_deg: 5.4,
  fx_px: 2117.1, fy_px: 2117.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 172.6002328, lat_deg: 45.6898707, height_m: 11.6, yaw_deg: 0.2, pitch_deg: 1.5,
  fx_px: 692.9, fy_px: 692.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 172.6045452, lat_deg: 45.68873, height_m: 10.4, yaw_deg: 20.1, pitch_deg: 7.7,
  fx_px: 1763.4, fy_px: 1763.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 172.6014557, lat_deg: 45.6920849, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 172.6043128, lat_deg: 45.6917274, height_m: 6.8}
