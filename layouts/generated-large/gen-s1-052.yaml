# Generated site 52 (seed 1): open harbour, coast facing 295 deg, 17 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-052
description: 'Generated site 52 (seed 1): open harbour, coast facing 295 deg, 17 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 173.5198802, lat_deg: -52.0011534}
land_file: gen-s1-052_land.geojson
domain: {lon_min_deg: 173.5028982, lat_min_deg: -52.0079482, lon_max_deg: 173.5368571, lat_max_deg: -51.9943561}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 236.2
    points:
    - [173.5237753, -51.9995642]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 173.5219848, lat_deg: -52.0042829, height_m: 20.9, yaw_deg: 297.2, pitch_deg: 4.7,
  fx_px: 1704.2, fy_px: 1704.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 173.5217542, lat_deg: -52.0048213, height_m: 22.3, yaw_deg: 289.8, pitch_deg: 4.4,
  fx_px: 1463.4, fy_px: 1463.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 173.5223398, lat_deg: -52.0041452, height_m: 19.4, yaw_deg: 293.0, pitch_deg: 5.2,
  fx_px: 1534.3, fy_px: 1534.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 173.5220119, lat_deg: -52.004283, height_m: 23.0, yaw_deg: 299.6, pitch_deg: 5.7,
  fx_px: 1510.8, fy_px: 1510.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 173.5252566, lat_deg: -51.9995985, height_m: 24.8, yaw_deg: 288.4, pitch_deg: 1.2,
  fx_px: 597.0, fy_px: 597.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 173.5253604, lat_deg: -51.9999334, height_m: 25.1, yaw_deg: 282.7, pitch_deg: 1.8,
  fx_px: 522.7, fy_px: 522.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 173.5253295, lat_deg: -51.9997221, height_m: 25.9, yaw_deg: 292.9, pitch_deg: 1.0,
  fx_px: 656.7, fy_px: 656.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 173.5236524, lat_deg: -52.001808, height_m: 31.3, yaw_deg: 296.1, pitch_deg: 2.8,
  fx_px: 508.8, fy_px: 508.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 173.5246181, lat_deg: -52.0006336, height_m: 33.9, yaw_deg: 322.8, pitch_deg: 1.6,
  fx_px: 713.3, fy_px: 713.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 173.5241789, lat_deg: -52.0011413, height_m: 19.9, yaw_deg: 270.6, pitch_deg: 6.3,
  fx_px: 1350.6, fy_px: 1350.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 173.5224934, lat_deg: -52.0035808, height_m: 25.0, yaw_deg: 322.4, pitch_deg: 7.0,
  fx_px: 633.0, fy_px: 633.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 173.5260988, lat_deg: -51.9987811, height_m: 26.6, yaw_deg: 274.6, pitch_deg: 1.6,
  fx_px: 521.1, fy_px: 521.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 173.5247448, lat_deg: -52.0006858, height_m: 8.8, yaw_deg: 323.4, pitch_deg: 3.1,
  fx_px: 1458.5, fy_px: 1458.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 173.5243876, lat_deg: -52.0008769, height_m: 17.8, yaw_deg: 291.5, pitch_deg: 2.9,
  fx_px: 1481.6, fy_px: 1481.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 173.5266151, lat_deg: -51.9982294, height_m: 21.6, yaw_deg: 319.2, pitch_deg: 7.1,
  fx_px: 1892.5, fy_px: 1892.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 173.5271032, lat_deg: -51.9975806, height_m: 32.1, yaw_deg: 261.0, pitch_deg: 7.7,
  fx_px: 474.4, fy_px: 474.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 173.5222054, lat_deg: -52.0041212, height_m: 16.2, yaw_deg: 291.3, pitch_deg: 5.0,
  fx_px: 1656.8, fy_px: 1656.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 173.5226778, lat_deg: -51.9992481, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 173.524675, lat_deg: -52.0004183, height_m: 7.0}
- {type: lidar, name: lidar_3, lon_deg: 173.523054, lat_deg: -52.0025651, height_m: 6.3}
- {type: lidar, name: lidar_4, lon_deg: 173.5248017, lat_deg: -52.0002287, height_m: 7.9}
- {type: lidar, name: lidar_5, lon_deg: 173.5247753, lat_deg: -52.0000872, height_m: 7.9}
- {type: lidar, name: lidar_6, lon_deg: 173.5246954, lat_deg: -51.9998909, height_m: 8.0}
