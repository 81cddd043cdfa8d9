# Generated site 37 (seed 1): basin harbour, coast facing 83 deg, 22 camera(s) and 8 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-037
description: 'Generated site 37 (seed 1): basin harbour, coast facing 83 deg, 22 camera(s) and 8 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 38.7576968, lat_deg: -23.8928549}
land_file: gen-s1-037_land.geojson
domain: {lon_min_deg: 38.7485223, lat_min_deg: -23.9016986, lon_max_deg: 38.7668701, lat_max_deg: -23.8840107}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 335.6
    points:
    - [38.7569278, -23.8903572]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 38.7566293, lat_deg: -23.8959799, height_m: 32.9, yaw_deg: 68.3, pitch_deg: 2.2,
  fx_px: 2041.8, fy_px: 2041.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 38.7565521, lat_deg: -23.8961468, height_m: 34.2, yaw_deg: 55.8, pitch_deg: 1.6,
  fx_px: 1686.1, fy_px: 1686.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 38.756609, lat_deg: -23.896269, height_m: 31.0, yaw_deg: 57.8, pitch_deg: 2.9,
  fx_px: 1933.4, fy_px: 1933.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 38.7566486, lat_deg: -23.8969315, height_m: 16.1, yaw_deg: 94.1, pitch_deg: 2.0,
  fx_px: 1475.5, fy_px: 1475.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 38.7562074, lat_deg: -23.8966101, height_m: 14.9, yaw_deg: 114.9, pitch_deg: 3.0,
  fx_px: 1783.0, fy_px: 1783.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 38.7564181, lat_deg: -23.8966961, height_m: 13.6, yaw_deg: 99.1, pitch_deg: 1.8,
  fx_px: 1725.3, fy_px: 1725.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 38.7552485, lat_deg: -23.8894371, height_m: 21.7, yaw_deg: 98.5, pitch_deg: 4.3,
  fx_px: 1553.7, fy_px: 1553.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 38.7553588, lat_deg: -23.8897045, height_m: 21.4, yaw_deg: 85.5, pitch_deg: 4.4,
  fx_px: 1492.4, fy_px: 1492.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 38.7552139, lat_deg: -23.8893364, height_m: 19.1, yaw_deg: 114.9, pitch_deg: 5.2,
  fx_px: 1635.0, fy_px: 1635.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 38.7552148, lat_deg: -23.8893639, height_m: 19.4, yaw_deg: 116.5, pitch_deg: 5.0,
  fx_px: 1514.5, fy_px: 1514.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 38.755184, lat_deg: -23.8914608, height_m: 29.7, yaw_deg: 109.9, pitch_deg: 5.7,
  fx_px: 1640.8, fy_px: 1640.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 38.7552686, lat_deg: -23.8879883, height_m: 30.8, yaw_deg: 105.9, pitch_deg: 5.3,
  fx_px: 1189.7, fy_px: 1189.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 38.7553555, lat_deg: -23.8886044, height_m: 13.4, yaw_deg: 62.9, pitch_deg: 4.0,
  fx_px: 608.2, fy_px: 608.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 38.7563712, lat_deg: -23.895686, height_m: 10.3, yaw_deg: 99.6, pitch_deg: 2.7,
  fx_px: 689.6, fy_px: 689.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 38.7551933, lat_deg: -23.8900541, height_m: 21.3, yaw_deg: 116.4, pitch_deg: 7.2,
  fx_px: 1202.5, fy_px: 1202.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 38.7551104, lat_deg: -23.8876622, height_m: 10.9, yaw_deg: 57.6, pitch_deg: 7.2,
  fx_px: 1732.1, fy_px: 1732.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 38.7561497, lat_deg: -23.8952965, height_m: 32.7, yaw_deg: 104.0, pitch_deg: 3.5,
  fx_px: 1910.0, fy_px: 1910.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 38.7552226, lat_deg: -23.8878237, height_m: 23.8, yaw_deg: 110.8, pitch_deg: 7.0,
  fx_px: 1303.2, fy_px: 1303.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 38.7553377, lat_deg: -23.8891983, height_m: 26.2, yaw_deg: 98.5, pitch_deg: 6.8,
  fx_px: 1898.3, fy_px: 1898.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 38.755504, lat_deg: -23.893689, height_m: 21.0, yaw_deg: 82.5, pitch_deg: 3.9,
  fx_px: 2037.4, fy_px: 2037.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 38.755414, lat_deg: -23.893968, height_m: 32.4, yaw_deg: 53.9, pitch_deg: 1.6,
  fx_px: 515.2, fy_px: 515.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 38.7552847, lat_deg: -23.8881184, height_m: 26.5, yaw_deg: 89.0, pitch_deg: 4.4,
  fx_px: 2044.5, fy_px: 2044.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 38.7587994, lat_deg: -23.8882582, height_m: 6.7}
- {type: lidar, name: lidar_2, lon_deg: 38.7585408, lat_deg: -23.8883158, height_m: 6.2}
- {type: lidar, name: lidar_3, lon_deg: 38.7589296, lat_deg: -23.888915, height_m: 5.4}
- {type: lidar, name: lidar_4, lon_deg: 38.758994, lat_deg: -23.8889486, height_m: 4.9}
- {type: lidar, name: lidar_5, lon_deg: 38.7552222, lat_deg: -23.8915121, height_m: 4.6}
- {type: lidar, name: lidar_6, lon_deg: 38.7553303, lat_deg: -23.8879615, height_m: 5.4}
- {type: lidar, name: lidar_7, lon_deg: 38.7554954, lat_deg: -23.8891778, height_m: 6.8}
- {type: lidar, name: lidar_8, lon_deg: 38.7550604, lat_deg: -23.89065, height_m: 6.3}
