# Generated site 17 (seed 2): basin harbour, coast facing 16 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-017
description: 'Generated site 17 (seed 2): basin harbour, coast facing 16 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 166.8550448, lat_deg: 35.2206785}
land_file: gen-s2-017_land.geojson
domain: {lon_min_deg: 166.8412173, lat_min_deg: 35.21333, lon_max_deg: 166.8688748, lat_max_deg: 35.2280254}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.2
    points:
    - [166.8530271, 35.219637]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 166.8569122, lat_deg: 35.2175636, height_m: 32.7, yaw_deg: 13.0, pitch_deg: 3.3,
  fx_px: 514.0, fy_px: 514.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 166.8603733, lat_deg: 35.2164543, height_m: 21.7, yaw_deg: 352.1, pitch_deg: 3.6,
  fx_px: 584.3, fy_px: 584.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 166.8599074, lat_deg: 35.2165582, height_m: 21.2, yaw_deg: 35.0, pitch_deg: 3.6,
  fx_px: 496.0, fy_px: 496.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 166.8514027, lat_deg: 35.2215209, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 166.8523687, lat_deg: 35.2213307, height_m: 7.9}
