# Generated site 94 (seed 1): basin harbour, coast facing 114 deg, 18 camera(s) and 10 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-094
description: 'Generated site 94 (seed 1): basin harbour, coast facing 114 deg, 18 camera(s) and 10 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 105.7000276, lat_deg: -28.5498358}
land_file: gen-s1-094_land.geojson
domain: {lon_min_deg: 105.6887865, lat_min_deg: -28.5569165, lon_max_deg: 105.7112672, lat_max_deg: -28.5427542}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 329.9
    points:
    - [105.7004205, -28.5468036]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 105.6990867, lat_deg: -28.5449114, height_m: 15.4, yaw_deg: 138.5, pitch_deg: 3.5,
  fx_px: 1930.6, fy_px: 1930.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 105.6991116, lat_deg: -28.5448833, height_m: 15.6, yaw_deg: 148.3, pitch_deg: 3.2,
  fx_px: 1588.1, fy_px: 1588.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 105.6987522, lat_deg: -28.54513, height_m: 16.5, yaw_deg: 143.6, pitch_deg: 2.7,
  fx_px: 1753.4, fy_px: 1753.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 105.6947797, lat_deg: -28.552692, height_m: 30.9, yaw_deg: 136.0, pitch_deg: 1.7,
  fx_px: 1827.7, fy_px: 1827.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 105.6946233, lat_deg: -28.552768, height_m: 29.4, yaw_deg: 144.1, pitch_deg: 2.1,
  fx_px: 2096.5, fy_px: 2096.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 105.6946232, lat_deg: -28.5528015, height_m: 33.7, yaw_deg: 120.7, pitch_deg: 1.7,
  fx_px: 1834.8, fy_px: 1834.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 105.6945713, lat_deg: -28.5531196, height_m: 28.8, yaw_deg: 132.5, pitch_deg: 2.5,
  fx_px: 1515.3, fy_px: 1515.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 105.6977617, lat_deg: -28.5474112, height_m: 15.4, yaw_deg: 119.3, pitch_deg: 2.4,
  fx_px: 1823.4, fy_px: 1823.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 105.6975853, lat_deg: -28.5479703, height_m: 16.1, yaw_deg: 116.5, pitch_deg: 2.0,
  fx_px: 1871.7, fy_px: 1871.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 105.6942174, lat_deg: -28.5537306, height_m: 22.4, yaw_deg: 78.7, pitch_deg: 2.9,
  fx_px: 1417.8, fy_px: 1417.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 105.6985743, lat_deg: -28.5460284, height_m: 25.2, yaw_deg: 86.9, pitch_deg: 7.5,
  fx_px: 1888.0, fy_px: 1888.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 105.6947689, lat_deg: -28.5528446, height_m: 13.6, yaw_deg: 145.2, pitch_deg: 3.0,
  fx_px: 1927.0, fy_px: 1927.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 105.6965891, lat_deg: -28.5495703, height_m: 21.9, yaw_deg: 84.0, pitch_deg: 6.8,
  fx_px: 1184.7, fy_px: 1184.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 105.6974397, lat_deg: -28.5480867, height_m: 33.0, yaw_deg: 82.5, pitch_deg: 3.5,
  fx_px: 1526.7, fy_px: 1526.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 105.6981561, lat_deg: -28.54687, height_m: 16.3, yaw_deg: 119.3, pitch_deg: 6.3,
  fx_px: 546.2, fy_px: 546.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 105.6952809, lat_deg: -28.5519727, height_m: 29.9, yaw_deg: 145.8, pitch_deg: 1.7,
  fx_px: 481.2, fy_px: 481.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 105.6958253, lat_deg: -28.5507896, height_m: 16.5, yaw_deg: 141.8, pitch_deg: 6.8,
  fx_px: 1612.5, fy_px: 1612.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 105.6970772, lat_deg: -28.5489673, height_m: 34.4, yaw_deg: 100.6, pitch_deg: 3.2,
  fx_px: 464.7, fy_px: 464.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 105.7033185, lat_deg: -28.5460283, height_m: 5.2}
- {type: lidar, name: lidar_2, lon_deg: 105.7032875, lat_deg: -28.5460019, height_m: 4.6}
- {type: lidar, name: lidar_3, lon_deg: 105.7030516, lat_deg: -28.546659, height_m: 5.2}
- {type: lidar, name: lidar_4, lon_deg: 105.6998439, lat_deg: -28.5431777, height_m: 5.9}
- {type: lidar, name: lidar_5, lon_deg: 105.6983897, lat_deg: -28.5464537, height_m: 7.6}
- {type: lidar, name: lidar_6, lon_deg: 105.6993591, lat_deg: -28.5445601, height_m: 4.3}
- {type: lidar, name: lidar_7, lon_deg: 105.6994003, lat_deg: -28.5445508, height_m: 5.1}
- {type: lidar, name: lidar_8, lon_deg: 105.6985979, lat_deg: -28.5460349, height_m: 6.7}
- {type: lidar, name: lidar_9, lon_deg: 105.6973686, lat_deg: -28.5484423, height_m: 7.4}
- {type: lidar, name: lidar_10, lon_deg: 105.6996396, lat_deg: -28.5438714, height_m: 7.6}
