# Generated site 87 (seed 2): open harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-087
description: 'Generated site 87 (seed 2): open harbour, coast facing 201 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -88.7288977, lat_deg: -51.235494}
land_file: gen-s2-087_land.geojson
domain: {lon_min_deg: -88.7417947, lat_min_deg: -51.243725, lon_max_deg: -88.7160053, lat_max_deg: -51.2272616}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.6
    points:
    - [-88.7255676, -51.2356772]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -88.7191415, lat_deg: -51.235352, height_m: 23.8, yaw_deg: 197.7, pitch_deg: 5.7,
  fx_px: 1572.3, fy_px: 1572.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -88.7316223, lat_deg: -51.2322495, height_m: 21.0, yaw_deg: 189.5, pitch_deg: 7.4,
  fx_px: 525.4, fy_px: 525.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -88.7198596, lat_deg: -51.2354488, height_m: 8.6, yaw_deg: 216.3, pitch_deg: 1.6,
  fx_px: 752.3, fy_px: 752.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -88.7261839, lat_deg: -51.236671, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: -88.7240833, lat_deg: -51.2347702, height_m: 4.2}
