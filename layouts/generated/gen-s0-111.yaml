# Generated site 111 (seed 0): basin harbour, coast facing 350 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-111
description: 'Generated site 111 (seed 0): basin harbour, coast facing 350 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -131.7756448, lat_deg: -36.12105}
land_file: gen-s0-111_land.geojson
domain: {lon_min_deg: -131.7859307, lat_min_deg: -36.1284012, lon_max_deg: -131.7653608, lat_max_deg: -36.1136979}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 249.7
    points:
    - [-131.7719388, -36.1227282]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -131.7814958, lat_deg: -36.1249033, height_m: 14.8, yaw_deg: 322.3, pitch_deg: 2.0,
  fx_px: 2329.6, fy_px: 2329.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -131.7757817, lat_deg: -36.1246702, height_m: 30.8, yaw_deg: 19.3, pitch_deg: 4.2,
  fx_px: 2417.5, fy_px: 2417.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -131.7818039, lat_deg: -36.1249777, height_m: 18.0, yaw_deg: 347.6, pitch_deg: 5.0,
  fx_px: 1448.3, fy_px: 1448.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -131.7815575, lat_deg: -36.1249178, height_m: 11.7, yaw_deg: 320.5, pitch_deg: 1.5,
  fx_px: 1222.9, fy_px: 1222.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -131.7711886, lat_deg: -36.1236478, height_m: 28.8, yaw_deg: 324.0, pitch_deg: 1.8,
  fx_px: 1521.8, fy_px: 1521.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -131.7730549, lat_deg: -36.1215383, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: -131.7739186, lat_deg: -36.1216924, height_m: 5.9}
