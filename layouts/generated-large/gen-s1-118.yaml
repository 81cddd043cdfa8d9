# Generated site 118 (seed 1): estuary harbour, coast facing 68 deg, 18 camera(s) and 8 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-118
description: 'Generated site 118 (seed 1): estuary harbour, coast facing 68 deg, 18 camera(s) and 8 LiDAR(s) (4
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 106.7876672, lat_deg: -50.9481825}
land_file: gen-s1-118_land.geojson
domain: {lon_min_deg: 106.7720112, lat_min_deg: -50.9547831, lon_max_deg: 106.8033188, lat_max_deg: -50.9415798}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 184.0
    points:
    - [106.7876162, -50.9467264]
    - [106.7248202, -50.9625388]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 106.7867945, lat_deg: -50.9541275, height_m: 33.8, yaw_deg: 71.0, pitch_deg: 5.9,
  fx_px: 1368.4, fy_px: 1368.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 106.7869166, lat_deg: -50.9541195, height_m: 34.7, yaw_deg: 86.3, pitch_deg: 6.7,
  fx_px: 1283.8, fy_px: 1283.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 106.78646, lat_deg: -50.9542278, height_m: 31.8, yaw_deg: 60.5, pitch_deg: 5.7,
  fx_px: 1189.8, fy_px: 1189.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 106.7871377, lat_deg: -50.9543497, height_m: 32.4, yaw_deg: 55.6, pitch_deg: 5.0,
  fx_px: 1341.1, fy_px: 1341.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 106.7854756, lat_deg: -50.9522754, height_m: 21.6, yaw_deg: 43.2, pitch_deg: 3.9,
  fx_px: 577.5, fy_px: 577.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 106.7853932, lat_deg: -50.952805, height_m: 21.5, yaw_deg: 44.9, pitch_deg: 4.2,
  fx_px: 677.7, fy_px: 677.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 106.7855906, lat_deg: -50.95265, height_m: 20.3, yaw_deg: 33.3, pitch_deg: 3.1,
  fx_px: 518.5, fy_px: 518.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 106.785065, lat_deg: -50.9518675, height_m: 20.4, yaw_deg: 42.6, pitch_deg: 3.1,
  fx_px: 627.8, fy_px: 627.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 106.7861088, lat_deg: -50.9529385, height_m: 32.1, yaw_deg: 41.5, pitch_deg: 1.5,
  fx_px: 755.2, fy_px: 755.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 106.7850912, lat_deg: -50.9517625, height_m: 29.8, yaw_deg: 60.7, pitch_deg: 1.3,
  fx_px: 725.5, fy_px: 725.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 106.7852419, lat_deg: -50.9519576, height_m: 20.8, yaw_deg: 55.5, pitch_deg: 2.8,
  fx_px: 1570.9, fy_px: 1570.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 106.7809359, lat_deg: -50.9445178, height_m: 16.6, yaw_deg: 80.7, pitch_deg: 7.0,
  fx_px: 2139.8, fy_px: 2139.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 106.7809844, lat_deg: -50.9443979, height_m: 15.0, yaw_deg: 94.1, pitch_deg: 7.9,
  fx_px: 1386.5, fy_px: 1386.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 106.7819432, lat_deg: -50.9462091, height_m: 32.0, yaw_deg: 85.5, pitch_deg: 1.5,
  fx_px: 1301.0, fy_px: 1301.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 106.7832603, lat_deg: -50.9490845, height_m: 10.4, yaw_deg: 60.4, pitch_deg: 1.1,
  fx_px: 731.1, fy_px: 731.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 106.7853775, lat_deg: -50.9521316, height_m: 21.2, yaw_deg: 74.3, pitch_deg: 4.4,
  fx_px: 643.2, fy_px: 643.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 106.783414, lat_deg: -50.9492895, height_m: 29.0, yaw_deg: 38.3, pitch_deg: 3.9,
  fx_px: 726.1, fy_px: 726.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 106.7838156, lat_deg: -50.9500133, height_m: 19.3, yaw_deg: 38.2, pitch_deg: 6.4,
  fx_px: 739.3, fy_px: 739.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 106.7867318, lat_deg: -50.9458844, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: 106.7863519, lat_deg: -50.946044, height_m: 7.7}
- {type: lidar, name: lidar_3, lon_deg: 106.7878927, lat_deg: -50.9477217, height_m: 5.7}
- {type: lidar, name: lidar_4, lon_deg: 106.7816383, lat_deg: -50.9493855, height_m: 4.3}
- {type: lidar, name: lidar_5, lon_deg: 106.7843949, lat_deg: -50.9506364, height_m: 6.3}
- {type: lidar, name: lidar_6, lon_deg: 106.7822215, lat_deg: -50.9464797, height_m: 4.9}
- {type: lidar, name: lidar_7, lon_deg: 106.7824614, lat_deg: -50.946842, height_m: 5.5}
- {type: lidar, name: lidar_8, lon_deg: 106.7836121, lat_deg: -50.9494499, height_m: 6.0}
