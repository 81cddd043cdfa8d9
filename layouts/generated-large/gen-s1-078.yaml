# Generated site 78 (seed 1): basin harbour, coast facing 78 deg, 16 camera(s) and 7 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-078
description: 'Generated site 78 (seed 1): basin harbour, coast facing 78 deg, 16 camera(s) and 7 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -3.9663076, lat_deg: 19.0720274}
land_file: gen-s1-078_land.geojson
domain: {lon_min_deg: -3.9770541, lat_min_deg: 19.064595, lon_max_deg: -3.9555601, lat_max_deg: 19.0794591}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 272.7
    points:
    - [-3.9660811, 19.07084]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -3.9690352, lat_deg: 19.0767055, height_m: 10.4, yaw_deg: 102.1, pitch_deg: 1.8,
  fx_px: 1356.2, fy_px: 1356.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -3.9690883, lat_deg: 19.0767223, height_m: 11.6, yaw_deg: 92.6, pitch_deg: 2.2,
  fx_px: 1466.6, fy_px: 1466.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -3.9688958, lat_deg: 19.0764166, height_m: 8.9, yaw_deg: 93.8, pitch_deg: 1.5,
  fx_px: 1266.6, fy_px: 1266.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -3.9691507, lat_deg: 19.0766894, height_m: 8.0, yaw_deg: 104.5, pitch_deg: 2.7,
  fx_px: 1574.8, fy_px: 1574.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -3.9685839, lat_deg: 19.0745209, height_m: 9.8, yaw_deg: 66.4, pitch_deg: 7.3,
  fx_px: 1861.2, fy_px: 1861.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -3.9687653, lat_deg: 19.0744395, height_m: 9.9, yaw_deg: 63.7, pitch_deg: 6.8,
  fx_px: 1543.7, fy_px: 1543.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -3.9685978, lat_deg: 19.0744785, height_m: 11.7, yaw_deg: 50.7, pitch_deg: 7.2,
  fx_px: 1708.3, fy_px: 1708.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -3.9674522, lat_deg: 19.0722345, height_m: 26.4, yaw_deg: 91.3, pitch_deg: 2.4,
  fx_px: 1360.9, fy_px: 1360.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -3.9678035, lat_deg: 19.0730302, height_m: 24.7, yaw_deg: 75.0, pitch_deg: 2.5,
  fx_px: 585.2, fy_px: 585.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -3.9668873, lat_deg: 19.0689143, height_m: 29.0, yaw_deg: 81.7, pitch_deg: 2.0,
  fx_px: 589.0, fy_px: 589.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -3.9670822, lat_deg: 19.0669421, height_m: 12.5, yaw_deg: 107.7, pitch_deg: 3.4,
  fx_px: 2187.4, fy_px: 2187.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -3.9686398, lat_deg: 19.0753335, height_m: 20.4, yaw_deg: 63.5, pitch_deg: 1.6,
  fx_px: 1508.3, fy_px: 1508.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -3.9668374, lat_deg: 19.0681739, height_m: 16.5, yaw_deg: 47.1, pitch_deg: 7.5,
  fx_px: 584.7, fy_px: 584.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -3.9674207, lat_deg: 19.0722949, height_m: 23.7, yaw_deg: 85.3, pitch_deg: 3.7,
  fx_px: 1730.3, fy_px: 1730.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -3.9674789, lat_deg: 19.0718016, height_m: 27.5, yaw_deg: 43.4, pitch_deg: 5.5,
  fx_px: 455.9, fy_px: 455.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -3.9670315, lat_deg: 19.0690003, height_m: 30.1, yaw_deg: 111.3, pitch_deg: 5.3,
  fx_px: 499.0, fy_px: 499.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -3.9647369, lat_deg: 19.0725718, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -3.96461, lat_deg: 19.0721746, height_m: 7.5}
- {type: lidar, name: lidar_3, lon_deg: -3.9648694, lat_deg: 19.0724998, height_m: 8.0}
- {type: lidar, name: lidar_4, lon_deg: -3.9645056, lat_deg: 19.0716342, height_m: 8.0}
- {type: lidar, name: lidar_5, lon_deg: -3.9650316, lat_deg: 19.0725409, height_m: 6.5}
- {type: lidar, name: lidar_6, lon_deg: -3.9674745, lat_deg: 19.0724566, height_m: 6.5}
- {type: lidar, name: lidar_7, lon_deg: -3.9674328, lat_deg: 19.0712483, height_m: 7.3}
