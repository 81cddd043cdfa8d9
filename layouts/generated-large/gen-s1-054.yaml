# Generated site 54 (seed 1): open harbour, coast facing 132 deg, 7 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-054
description: 'Generated site 54 (seed 1): open harbour, coast facing 132 deg, 7 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 175.2017175, lat_deg: 59.6778069}
land_file: gen-s1-054_land.geojson
domain: {lon_min_deg: 175.1813139, lat_min_deg: 59.6712745, lon_max_deg: 175.222129, lat_max_deg: 59.6843361}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 250.5
    points:
    - [175.1984858, 59.6801834]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 175.1946472, lat_deg: 59.6793683, height_m: 21.5, yaw_deg: 101.2, pitch_deg: 1.1,
  fx_px: 697.2, fy_px: 697.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 175.1945502, lat_deg: 59.6792845, height_m: 19.6, yaw_deg: 112.7, pitch_deg: 1.9,
  fx_px: 1186.0, fy_px: 1186.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 175.1942979, lat_deg: 59.6792682, height_m: 18.5, yaw_deg: 109.1, pitch_deg: 2.0,
  fx_px: 613.4, fy_px: 613.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 175.19413, lat_deg: 59.6790061, height_m: 23.5, yaw_deg: 105.2, pitch_deg: 1.5,
  fx_px: 610.6, fy_px: 610.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 175.189534, lat_deg: 59.6768918, height_m: 20.1, yaw_deg: 115.9, pitch_deg: 4.3,
  fx_px: 1403.3, fy_px: 1403.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 175.1952691, lat_deg: 59.6796399, height_m: 13.1, yaw_deg: 161.7, pitch_deg: 2.6,
  fx_px: 504.0, fy_px: 504.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 175.1935612, lat_deg: 59.6788105, height_m: 27.5, yaw_deg: 120.2, pitch_deg: 1.6,
  fx_px: 2415.3, fy_px: 2415.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 175.1977326, lat_deg: 59.6812458, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 175.1997764, lat_deg: 59.6796004, height_m: 7.3}
- {type: lidar, name: lidar_3, lon_deg: 175.199321, lat_deg: 59.6798236, height_m: 7.9}
