# Generated site 86 (seed 1): estuary harbour, coast facing 24 deg, 18 camera(s) and 9 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-086
description: 'Generated site 86 (seed 1): estuary harbour, coast facing 24 deg, 18 camera(s) and 9 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 18.94494, lat_deg: -28.7539499}
land_file: gen-s1-086_land.geojson
domain: {lon_min_deg: 18.9355318, lat_min_deg: -28.7627032, lon_max_deg: 18.9543466, lat_max_deg: -28.7451959}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 171.9
    points:
    - [18.9423032, -28.7552648]
    - [18.9249514, -28.7890744]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 18.9423913, lat_deg: -28.7577957, height_m: 20.5, yaw_deg: 46.7, pitch_deg: 3.3,
  fx_px: 2359.1, fy_px: 2359.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 18.9425167, lat_deg: -28.757918, height_m: 18.7, yaw_deg: 37.8, pitch_deg: 4.1,
  fx_px: 2436.8, fy_px: 2436.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 18.9395349, lat_deg: -28.7562746, height_m: 19.0, yaw_deg: 29.7, pitch_deg: 2.0,
  fx_px: 541.5, fy_px: 541.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 18.939068, lat_deg: -28.7563096, height_m: 16.3, yaw_deg: 20.3, pitch_deg: 1.1,
  fx_px: 472.8, fy_px: 472.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 18.9394802, lat_deg: -28.7562412, height_m: 20.2, yaw_deg: 28.8, pitch_deg: 2.8,
  fx_px: 476.0, fy_px: 476.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 18.939183, lat_deg: -28.7561148, height_m: 15.0, yaw_deg: 56.9, pitch_deg: 7.9,
  fx_px: 498.3, fy_px: 498.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 18.938999, lat_deg: -28.7567388, height_m: 15.4, yaw_deg: 58.5, pitch_deg: 7.0,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 18.9392306, lat_deg: -28.756059, height_m: 14.5, yaw_deg: 50.5, pitch_deg: 7.6,
  fx_px: 501.5, fy_px: 501.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 18.9389288, lat_deg: -28.756325, height_m: 14.7, yaw_deg: 48.6, pitch_deg: 8.0,
  fx_px: 528.3, fy_px: 528.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 18.9487312, lat_deg: -28.7610235, height_m: 12.6, yaw_deg: 9.2, pitch_deg: 5.6,
  fx_px: 1597.4, fy_px: 1597.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 18.9441425, lat_deg: -28.758667, height_m: 29.3, yaw_deg: 352.9, pitch_deg: 2.4,
  fx_px: 543.1, fy_px: 543.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 18.9427879, lat_deg: -28.7582554, height_m: 17.0, yaw_deg: 57.3, pitch_deg: 6.1,
  fx_px: 539.0, fy_px: 539.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 18.9482266, lat_deg: -28.7603695, height_m: 23.9, yaw_deg: 15.3, pitch_deg: 6.3,
  fx_px: 555.8, fy_px: 555.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 18.9399429, lat_deg: -28.7564253, height_m: 31.2, yaw_deg: 34.1, pitch_deg: 6.4,
  fx_px: 1426.4, fy_px: 1426.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 18.9424007, lat_deg: -28.7577235, height_m: 28.1, yaw_deg: 16.2, pitch_deg: 6.3,
  fx_px: 1612.6, fy_px: 1612.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 18.9366779, lat_deg: -28.7551287, height_m: 26.3, yaw_deg: 29.7, pitch_deg: 2.6,
  fx_px: 480.5, fy_px: 480.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 18.9455148, lat_deg: -28.759367, height_m: 14.3, yaw_deg: 0.6, pitch_deg: 4.7,
  fx_px: 582.0, fy_px: 582.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 18.9366425, lat_deg: -28.7552774, height_m: 34.6, yaw_deg: 40.0, pitch_deg: 3.9,
  fx_px: 1489.7, fy_px: 1489.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 18.9412921, lat_deg: -28.7550897, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: 18.9416905, lat_deg: -28.7588007, height_m: 6.6}
- {type: lidar, name: lidar_3, lon_deg: 18.9431203, lat_deg: -28.7558181, height_m: 7.9}
- {type: lidar, name: lidar_4, lon_deg: 18.942984, lat_deg: -28.755948, height_m: 8.0}
- {type: lidar, name: lidar_5, lon_deg: 18.9431056, lat_deg: -28.7557811, height_m: 7.0}
- {type: lidar, name: lidar_6, lon_deg: 18.9430503, lat_deg: -28.7558753, height_m: 7.7}
- {type: lidar, name: lidar_7, lon_deg: 18.940093, lat_deg: -28.7565743, height_m: 4.5}
- {type: lidar, name: lidar_8, lon_deg: 18.9374804, lat_deg: -28.7559838, height_m: 7.0}
- {type: lidar, name: lidar_9, lon_deg: 18.9385222, lat_deg: -28.7560693, height_m: 5.3}
