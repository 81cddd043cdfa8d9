# Generated site 97 (seed 1): open harbour, coast facing 140 deg, 13 camera(s) and 7 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-097
description: 'Generated site 97 (seed 1): open harbour, coast facing 140 deg, 13 camera(s) and 7 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 114.044288, lat_deg: -19.1533806}
land_file: gen-s1-097_land.geojson
domain: {lon_min_deg: 114.0343065, lat_min_deg: -19.1613344, lon_max_deg: 114.0542685, lat_max_deg: -19.1454261}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 205.0
    points:
    - [114.0413845, -19.1510436]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 114.0379971, lat_deg: -19.1536758, height_m: 30.5, yaw_deg: 157.1, pitch_deg: 4.8,
  fx_px: 1404.2, fy_px: 1404.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 114.0380462, lat_deg: -19.15352, height_m: 30.2, yaw_deg: 163.6, pitch_deg: 4.3,
  fx_px: 1270.5, fy_px: 1270.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 114.0380745, lat_deg: -19.1536565, height_m: 28.0, yaw_deg: 165.7, pitch_deg: 5.7,
  fx_px: 1377.5, fy_px: 1377.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 114.0396424, lat_deg: -19.1520264, height_m: 9.0, yaw_deg: 118.0, pitch_deg: 2.4,
  fx_px: 611.6, fy_px: 611.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 114.0397039, lat_deg: -19.1519951, height_m: 10.6, yaw_deg: 110.5, pitch_deg: 3.4,
  fx_px: 722.2, fy_px: 722.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 114.0396986, lat_deg: -19.1518428, height_m: 8.0, yaw_deg: 133.2, pitch_deg: 3.0,
  fx_px: 615.7, fy_px: 615.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 114.043812, lat_deg: -19.1477532, height_m: 31.6, yaw_deg: 120.0, pitch_deg: 4.6,
  fx_px: 2027.1, fy_px: 2027.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 114.0433733, lat_deg: -19.148051, height_m: 23.7, yaw_deg: 137.7, pitch_deg: 5.8,
  fx_px: 2133.9, fy_px: 2133.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 114.0435077, lat_deg: -19.148102, height_m: 33.2, yaw_deg: 150.9, pitch_deg: 2.1,
  fx_px: 753.9, fy_px: 753.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 114.0380596, lat_deg: -19.1535612, height_m: 29.4, yaw_deg: 132.0, pitch_deg: 8.0,
  fx_px: 1416.8, fy_px: 1416.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 114.046022, lat_deg: -19.1459363, height_m: 22.0, yaw_deg: 124.7, pitch_deg: 4.8,
  fx_px: 701.3, fy_px: 701.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 114.045506, lat_deg: -19.1463651, height_m: 20.7, yaw_deg: 162.2, pitch_deg: 4.4,
  fx_px: 2213.3, fy_px: 2213.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 114.0396233, lat_deg: -19.1520743, height_m: 12.0, yaw_deg: 159.3, pitch_deg: 7.5,
  fx_px: 513.7, fy_px: 513.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 114.0414303, lat_deg: -19.1502456, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 114.0416995, lat_deg: -19.1514056, height_m: 4.1}
- {type: lidar, name: lidar_3, lon_deg: 114.0415815, lat_deg: -19.1512464, height_m: 4.0}
- {type: lidar, name: lidar_4, lon_deg: 114.0416122, lat_deg: -19.1513606, height_m: 4.0}
- {type: lidar, name: lidar_5, lon_deg: 114.0415828, lat_deg: -19.1501268, height_m: 4.3}
- {type: lidar, name: lidar_6, lon_deg: 114.0389343, lat_deg: -19.1527797, height_m: 4.7}
- {type: lidar, name: lidar_7, lon_deg: 114.042606, lat_deg: -19.1491853, height_m: 6.0}
