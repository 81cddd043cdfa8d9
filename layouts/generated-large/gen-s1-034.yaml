# Generated site 34 (seed 1): basin harbour, coast facing 173 deg, 19 camera(s) and 8 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-034
description: 'Generated site 34 (seed 1): basin harbour, coast facing 173 deg, 19 camera(s) and 8 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 35.9182414, lat_deg: 40.0695999}
land_file: gen-s1-034_land.geojson
domain: {lon_min_deg: 35.9064063, lat_min_deg: 40.0621631, lon_max_deg: 35.930079, lat_max_deg: 40.0770355}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 268.6
    points:
    - [35.9133246, 40.0710447]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 35.9134889, lat_deg: 40.0721188, height_m: 17.3, yaw_deg: 152.6, pitch_deg: 6.9,
  fx_px: 2213.1, fy_px: 2213.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 35.9137633, lat_deg: 40.0723718, height_m: 16.6, yaw_deg: 149.6, pitch_deg: 6.9,
  fx_px: 2465.9, fy_px: 2465.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 35.918559, lat_deg: 40.0720322, height_m: 20.6, yaw_deg: 141.1, pitch_deg: 6.0,
  fx_px: 1825.3, fy_px: 1825.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 35.9185594, lat_deg: 40.0722966, height_m: 20.0, yaw_deg: 156.6, pitch_deg: 5.0,
  fx_px: 2188.0, fy_px: 2188.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 35.9250262, lat_deg: 40.0727252, height_m: 16.7, yaw_deg: 146.1, pitch_deg: 6.4,
  fx_px: 2094.9, fy_px: 2094.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 35.9253797, lat_deg: 40.0728308, height_m: 14.2, yaw_deg: 159.5, pitch_deg: 5.7,
  fx_px: 2094.8, fy_px: 2094.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 35.9247422, lat_deg: 40.0727097, height_m: 17.0, yaw_deg: 143.2, pitch_deg: 5.6,
  fx_px: 2279.9, fy_px: 2279.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 35.9251405, lat_deg: 40.0727232, height_m: 17.5, yaw_deg: 151.6, pitch_deg: 6.1,
  fx_px: 2129.6, fy_px: 2129.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 35.9200829, lat_deg: 40.0721969, height_m: 12.1, yaw_deg: 141.1, pitch_deg: 7.5,
  fx_px: 1570.9, fy_px: 1570.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 35.9200777, lat_deg: 40.072506, height_m: 10.4, yaw_deg: 142.4, pitch_deg: 7.9,
  fx_px: 1524.8, fy_px: 1524.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 35.9134656, lat_deg: 40.0720919, height_m: 20.1, yaw_deg: 190.2, pitch_deg: 4.7,
  fx_px: 473.0, fy_px: 473.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 35.923382, lat_deg: 40.0725199, height_m: 28.1, yaw_deg: 202.1, pitch_deg: 5.8,
  fx_px: 1787.9, fy_px: 1787.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 35.9129418, lat_deg: 40.0720397, height_m: 11.5, yaw_deg: 141.2, pitch_deg: 6.0,
  fx_px: 2206.2, fy_px: 2206.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 35.9240645, lat_deg: 40.0725388, height_m: 10.3, yaw_deg: 145.8, pitch_deg: 1.2,
  fx_px: 1908.3, fy_px: 1908.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 35.9128704, lat_deg: 40.0720136, height_m: 21.3, yaw_deg: 182.0, pitch_deg: 3.4,
  fx_px: 2216.0, fy_px: 2216.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 35.912041, lat_deg: 40.0717854, height_m: 24.0, yaw_deg: 140.7, pitch_deg: 3.3,
  fx_px: 2012.7, fy_px: 2012.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 35.9171431, lat_deg: 40.0721748, height_m: 18.1, yaw_deg: 167.4, pitch_deg: 5.2,
  fx_px: 633.9, fy_px: 633.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 35.9119473, lat_deg: 40.0717842, height_m: 33.0, yaw_deg: 207.0, pitch_deg: 6.1,
  fx_px: 527.1, fy_px: 527.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 35.9157525, lat_deg: 40.0722298, height_m: 32.0, yaw_deg: 187.2, pitch_deg: 2.6,
  fx_px: 536.6, fy_px: 536.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 35.9156464, lat_deg: 40.0700225, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: 35.9150389, lat_deg: 40.0699272, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: 35.9172052, lat_deg: 40.0721468, height_m: 6.9}
- {type: lidar, name: lidar_4, lon_deg: 35.9092605, lat_deg: 40.0711205, height_m: 6.3}
- {type: lidar, name: lidar_5, lon_deg: 35.9094187, lat_deg: 40.0711225, height_m: 6.5}
- {type: lidar, name: lidar_6, lon_deg: 35.9092108, lat_deg: 40.0710304, height_m: 5.9}
- {type: lidar, name: lidar_7, lon_deg: 35.9154925, lat_deg: 40.0720974, height_m: 6.3}
- {type: lidar, name: lidar_8, lon_deg: 35.9178071, lat_deg: 40.0720418, height_m: 7.6}
