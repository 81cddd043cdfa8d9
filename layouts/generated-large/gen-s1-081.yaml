# Generated site 81 (seed 1): estuary harbour, coast facing 207 deg, 25 camera(s) and 9 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-081
description: 'Generated site 81 (seed 1): estuary harbour, coast facing 207 deg, 25 camera(s) and 9 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 78.361106, lat_deg: -41.3430406}
land_file: gen-s1-081_land.geojson
domain: {lon_min_deg: 78.3485527, lat_min_deg: -41.351898, lon_max_deg: 78.3736559, lat_max_deg: -41.3341817}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 189.8
    points:
    - [78.3655882, -41.3437767]
    - [78.3901889, -41.3074779]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 78.3600361, lat_deg: -41.3387648, height_m: 11.0, yaw_deg: 181.0, pitch_deg: 4.3,
  fx_px: 2311.1, fy_px: 2311.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 78.3601515, lat_deg: -41.3387365, height_m: 12.8, yaw_deg: 180.7, pitch_deg: 3.9,
  fx_px: 2284.2, fy_px: 2284.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 78.3643671, lat_deg: -41.3401411, height_m: 33.6, yaw_deg: 224.5, pitch_deg: 3.7,
  fx_px: 508.8, fy_px: 508.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 78.3643326, lat_deg: -41.3399771, height_m: 35.0, yaw_deg: 227.8, pitch_deg: 4.6,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 78.3642729, lat_deg: -41.3401905, height_m: 32.0, yaw_deg: 235.6, pitch_deg: 4.3,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 78.3644297, lat_deg: -41.3398877, height_m: 35.0, yaw_deg: 211.2, pitch_deg: 3.5,
  fx_px: 517.6, fy_px: 517.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 78.3558906, lat_deg: -41.3365805, height_m: 31.6, yaw_deg: 192.5, pitch_deg: 5.9,
  fx_px: 1165.7, fy_px: 1165.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 78.3560217, lat_deg: -41.3365672, height_m: 32.1, yaw_deg: 197.7, pitch_deg: 6.5,
  fx_px: 731.0, fy_px: 731.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 78.3660354, lat_deg: -41.3406455, height_m: 20.9, yaw_deg: 190.5, pitch_deg: 4.0,
  fx_px: 644.1, fy_px: 644.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 78.3662881, lat_deg: -41.3402791, height_m: 20.9, yaw_deg: 182.3, pitch_deg: 4.4,
  fx_px: 731.6, fy_px: 731.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 78.3660702, lat_deg: -41.340786, height_m: 22.5, yaw_deg: 185.4, pitch_deg: 4.1,
  fx_px: 582.8, fy_px: 582.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 78.3662575, lat_deg: -41.3405145, height_m: 19.3, yaw_deg: 193.3, pitch_deg: 3.4,
  fx_px: 700.8, fy_px: 700.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 78.3662384, lat_deg: -41.3406431, height_m: 10.7, yaw_deg: 172.3, pitch_deg: 6.1,
  fx_px: 1368.8, fy_px: 1368.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 78.3610345, lat_deg: -41.3391442, height_m: 8.4, yaw_deg: 173.5, pitch_deg: 7.2,
  fx_px: 550.3, fy_px: 550.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 78.3650271, lat_deg: -41.3402315, height_m: 23.6, yaw_deg: 192.3, pitch_deg: 4.3,
  fx_px: 1413.2, fy_px: 1413.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 78.3571311, lat_deg: -41.3371244, height_m: 12.6, yaw_deg: 187.3, pitch_deg: 2.0,
  fx_px: 591.4, fy_px: 591.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 78.3624529, lat_deg: -41.3396118, height_m: 10.4, yaw_deg: 190.7, pitch_deg: 3.0,
  fx_px: 1553.7, fy_px: 1553.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 78.3631614, lat_deg: -41.3397191, height_m: 15.4, yaw_deg: 211.0, pitch_deg: 3.6,
  fx_px: 1734.1, fy_px: 1734.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 78.3632701, lat_deg: -41.3397786, height_m: 23.0, yaw_deg: 233.1, pitch_deg: 7.4,
  fx_px: 750.8, fy_px: 750.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 78.3616889, lat_deg: -41.3393531, height_m: 10.9, yaw_deg: 202.2, pitch_deg: 4.9,
  fx_px: 1721.2, fy_px: 1721.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 78.3612266, lat_deg: -41.3392874, height_m: 23.5, yaw_deg: 183.2, pitch_deg: 7.6,
  fx_px: 1329.5, fy_px: 1329.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 78.3631294, lat_deg: -41.3397838, height_m: 28.3, yaw_deg: 238.6, pitch_deg: 7.7,
  fx_px: 745.0, fy_px: 745.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 78.3624375, lat_deg: -41.3396938, height_m: 20.6, yaw_deg: 180.8, pitch_deg: 3.6,
  fx_px: 484.0, fy_px: 484.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 78.3633341, lat_deg: -41.3397784, height_m: 34.9, yaw_deg: 183.1, pitch_deg: 6.8,
  fx_px: 2012.5, fy_px: 2012.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 78.3711845, lat_deg: -41.3428774, height_m: 12.4, yaw_deg: 183.8, pitch_deg: 2.8,
  fx_px: 577.3, fy_px: 577.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 78.3644741, lat_deg: -41.343115, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 78.3668418, lat_deg: -41.3394581, height_m: 7.4}
- {type: lidar, name: lidar_3, lon_deg: 78.3668506, lat_deg: -41.3390563, height_m: 7.6}
- {type: lidar, name: lidar_4, lon_deg: 78.3666035, lat_deg: -41.3395387, height_m: 7.0}
- {type: lidar, name: lidar_5, lon_deg: 78.3669525, lat_deg: -41.3440695, height_m: 6.1}
- {type: lidar, name: lidar_6, lon_deg: 78.3643366, lat_deg: -41.3401787, height_m: 7.3}
- {type: lidar, name: lidar_7, lon_deg: 78.3696962, lat_deg: -41.3421365, height_m: 6.6}
- {type: lidar, name: lidar_8, lon_deg: 78.3700365, lat_deg: -41.3423055, height_m: 7.0}
- {type: lidar, name: lidar_9, lon_deg: 78.3706299, lat_deg: -41.3425645, height_m: 4.5}
