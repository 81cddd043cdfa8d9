# Generated site 151 (seed 2): basin harbour, coast facing 100 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-151
description: 'Generated site 151 (seed 2): basin harbour, coast facing 100 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 131.3136751, lat_deg: 44.2299383}
land_file: gen-s2-151_land.geojson
domain: {lon_min_deg: 131.2983066, lat_min_deg: 44.2210245, lon_max_deg: 131.3290483, lat_max_deg: 44.2388501}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 296.1
    points:
    - [131.3099039, 44.2264514]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 131.3081896, lat_deg: 44.2315242, height_m: 16.6, yaw_deg: 96.1, pitch_deg: 2.7,
  fx_px: 737.6, fy_px: 737.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 131.3081746, lat_deg: 44.2314876, height_m: 16.7, yaw_deg: 75.6, pitch_deg: 7.3,
  fx_px: 513.5, fy_px: 513.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 131.3078293, lat_deg: 44.2284717, height_m: 22.1, yaw_deg: 110.9, pitch_deg: 2.2,
  fx_px: 1756.7, fy_px: 1756.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 131.3129026, lat_deg: 44.2268629, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 131.3129776, lat_deg: 44.2273617, height_m: 4.4}
