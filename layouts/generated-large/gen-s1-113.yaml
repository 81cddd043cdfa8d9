# Generated site 113 (seed 1): estuary harbour, coast facing 25 deg, 19 camera(s) and 10 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-113
description: 'Generated site 113 (seed 1): estuary harbour, coast facing 25 deg, 19 camera(s) and 10 LiDAR(s) (6
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -26.4028889, lat_deg: 51.1033612}
land_file: gen-s1-113_land.geojson
domain: {lon_min_deg: -26.4203748, lat_min_deg: 51.0965502, lon_max_deg: -26.385398, lat_max_deg: 51.1101697}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 181.8
    points:
    - [-26.4021367, 51.10108]
    - [-26.4338372, 51.059128]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -26.4067348, lat_deg: 51.1006772, height_m: 14.6, yaw_deg: 27.7, pitch_deg: 4.2,
  fx_px: 507.0, fy_px: 507.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -26.4063943, lat_deg: 51.1002916, height_m: 13.5, yaw_deg: 27.9, pitch_deg: 4.4,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -26.4121712, lat_deg: 51.1014704, height_m: 20.4, yaw_deg: 1.6, pitch_deg: 7.2,
  fx_px: 681.5, fy_px: 681.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -26.4117629, lat_deg: 51.1014641, height_m: 23.3, yaw_deg: 359.4, pitch_deg: 7.4,
  fx_px: 738.5, fy_px: 738.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -26.4012625, lat_deg: 51.0982812, height_m: 12.6, yaw_deg: 13.7, pitch_deg: 5.2,
  fx_px: 1381.0, fy_px: 1381.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -26.4016849, lat_deg: 51.0979592, height_m: 12.9, yaw_deg: 20.6, pitch_deg: 4.9,
  fx_px: 1355.6, fy_px: 1355.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -26.4011759, lat_deg: 51.0984465, height_m: 14.2, yaw_deg: 7.1, pitch_deg: 5.4,
  fx_px: 1343.1, fy_px: 1343.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -26.4052166, lat_deg: 51.0999161, height_m: 10.9, yaw_deg: 54.9, pitch_deg: 2.3,
  fx_px: 628.8, fy_px: 628.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -26.4054123, lat_deg: 51.0997584, height_m: 12.9, yaw_deg: 52.4, pitch_deg: 2.4,
  fx_px: 534.5, fy_px: 534.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -26.404447, lat_deg: 51.1003476, height_m: 8.0, yaw_deg: 58.1, pitch_deg: 3.1,
  fx_px: 608.8, fy_px: 608.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -26.4122513, lat_deg: 51.101612, height_m: 9.8, yaw_deg: 44.9, pitch_deg: 6.2,
  fx_px: 2346.5, fy_px: 2346.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -26.4094879, lat_deg: 51.1012795, height_m: 8.9, yaw_deg: 11.3, pitch_deg: 2.0,
  fx_px: 1546.6, fy_px: 1546.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -26.4100905, lat_deg: 51.1014079, height_m: 15.7, yaw_deg: 20.5, pitch_deg: 1.7,
  fx_px: 2426.4, fy_px: 2426.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -26.4127834, lat_deg: 51.1019612, height_m: 14.8, yaw_deg: 58.7, pitch_deg: 3.5,
  fx_px: 1436.3, fy_px: 1436.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -26.4118631, lat_deg: 51.1013498, height_m: 31.9, yaw_deg: 27.3, pitch_deg: 6.1,
  fx_px: 753.2, fy_px: 753.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -26.4125129, lat_deg: 51.1018229, height_m: 12.9, yaw_deg: 14.4, pitch_deg: 5.2,
  fx_px: 534.5, fy_px: 534.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -26.4071456, lat_deg: 51.1008606, height_m: 15.2, yaw_deg: 32.3, pitch_deg: 3.0,
  fx_px: 2463.2, fy_px: 2463.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -26.4005582, lat_deg: 51.0983207, height_m: 30.6, yaw_deg: 23.3, pitch_deg: 2.0,
  fx_px: 1434.6, fy_px: 1434.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -26.4066408, lat_deg: 51.1005992, height_m: 26.9, yaw_deg: 41.1, pitch_deg: 3.2,
  fx_px: 1455.7, fy_px: 1455.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -26.4032041, lat_deg: 51.0972264, height_m: 4.3}
- {type: lidar, name: lidar_2, lon_deg: -26.40368, lat_deg: 51.1013137, height_m: 7.4}
- {type: lidar, name: lidar_3, lon_deg: -26.4008759, lat_deg: 51.1004729, height_m: 6.1}
- {type: lidar, name: lidar_4, lon_deg: -26.4010266, lat_deg: 51.1002352, height_m: 6.3}
- {type: lidar, name: lidar_5, lon_deg: -26.4015604, lat_deg: 51.0984518, height_m: 4.4}
- {type: lidar, name: lidar_6, lon_deg: -26.4070073, lat_deg: 51.1009921, height_m: 7.5}
- {type: lidar, name: lidar_7, lon_deg: -26.398693, lat_deg: 51.0985475, height_m: 7.8}
- {type: lidar, name: lidar_8, lon_deg: -26.3999656, lat_deg: 51.098538, height_m: 4.6}
- {type: lidar, name: lidar_9, lon_deg: -26.3979865, lat_deg: 51.0983289, height_m: 6.3}
- {type: lidar, name: lidar_10, lon_deg: -26.3982095, lat_deg: 51.0982449, height_m: 5.9}
