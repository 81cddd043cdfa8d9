# Generated site 164 (seed 2): basin harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-164
description: 'Generated site 164 (seed 2): basin harbour, coast facing 10 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 20.1093924, lat_deg: -39.1313949}
land_file: gen-s2-164_land.geojson
domain: {lon_min_deg: 20.0964898, lat_min_deg: -39.138866, lon_max_deg: 20.1222922, lat_max_deg: -39.1239223}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 280.7
    points:
    - [20.1075986, -39.1329791]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 20.1128159, lat_deg: -39.1347258, height_m: 18.7, yaw_deg: 40.2, pitch_deg: 5.3,
  fx_px: 1552.9, fy_px: 1552.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 20.1146743, lat_deg: -39.1350529, height_m: 15.6, yaw_deg: 13.7, pitch_deg: 2.0,
  fx_px: 598.8, fy_px: 598.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 20.1045423, lat_deg: -39.1341681, height_m: 15.5, yaw_deg: 40.2, pitch_deg: 6.7,
  fx_px: 1299.5, fy_px: 1299.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 20.1066621, lat_deg: -39.131233, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: 20.1059798, lat_deg: -39.1311727, height_m: 4.9}
