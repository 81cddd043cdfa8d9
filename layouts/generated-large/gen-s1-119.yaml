# Generated site 119 (seed 1): open harbour, coast facing 262 deg, 23 camera(s) and 11 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-119
description: 'Generated site 119 (seed 1): open harbour, coast facing 262 deg, 23 camera(s) and 11 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 139.0612899, lat_deg: 38.5546244}
land_file: gen-s1-119_land.geojson
domain: {lon_min_deg: 139.0486463, lat_min_deg: 38.5456221, lon_max_deg: 139.0739367, lat_max_deg: 38.5636252}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 210.5
    points:
    - [139.0648585, 38.550877]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 139.0635055, lat_deg: 38.5605241, height_m: 20.8, yaw_deg: 273.3, pitch_deg: 7.2,
  fx_px: 1703.7, fy_px: 1703.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 139.063667, lat_deg: 38.560331, height_m: 18.2, yaw_deg: 275.0, pitch_deg: 6.4,
  fx_px: 1804.4, fy_px: 1804.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 139.0656956, lat_deg: 38.5506515, height_m: 14.8, yaw_deg: 236.3, pitch_deg: 7.5,
  fx_px: 1496.2, fy_px: 1496.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 139.0659909, lat_deg: 38.5504564, height_m: 15.4, yaw_deg: 234.7, pitch_deg: 7.8,
  fx_px: 1599.7, fy_px: 1599.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 139.0658107, lat_deg: 38.5507514, height_m: 12.7, yaw_deg: 232.4, pitch_deg: 7.9,
  fx_px: 1246.4, fy_px: 1246.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 139.0661175, lat_deg: 38.5508557, height_m: 14.5, yaw_deg: 236.4, pitch_deg: 8.0,
  fx_px: 1732.3, fy_px: 1732.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 139.0657602, lat_deg: 38.5523691, height_m: 14.5, yaw_deg: 295.3, pitch_deg: 5.1,
  fx_px: 736.5, fy_px: 736.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 139.0655735, lat_deg: 38.5517657, height_m: 15.2, yaw_deg: 283.6, pitch_deg: 6.0,
  fx_px: 1250.1, fy_px: 1250.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 139.0656613, lat_deg: 38.5523747, height_m: 15.6, yaw_deg: 281.8, pitch_deg: 4.4,
  fx_px: 1305.4, fy_px: 1305.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 139.0655679, lat_deg: 38.5553862, height_m: 15.6, yaw_deg: 283.4, pitch_deg: 3.4,
  fx_px: 526.4, fy_px: 526.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 139.0655849, lat_deg: 38.5558419, height_m: 14.9, yaw_deg: 283.5, pitch_deg: 2.8,
  fx_px: 504.1, fy_px: 504.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 139.0652362, lat_deg: 38.5563288, height_m: 31.2, yaw_deg: 231.7, pitch_deg: 3.0,
  fx_px: 1273.2, fy_px: 1273.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 139.0642298, lat_deg: 38.5577284, height_m: 30.6, yaw_deg: 231.6, pitch_deg: 3.1,
  fx_px: 1904.1, fy_px: 1904.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 139.065653, lat_deg: 38.5549287, height_m: 21.3, yaw_deg: 285.1, pitch_deg: 6.7,
  fx_px: 1353.4, fy_px: 1353.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 139.0635132, lat_deg: 38.5608357, height_m: 11.0, yaw_deg: 273.3, pitch_deg: 6.2,
  fx_px: 537.5, fy_px: 537.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 139.0648233, lat_deg: 38.5567677, height_m: 27.2, yaw_deg: 226.8, pitch_deg: 5.9,
  fx_px: 2231.8, fy_px: 2231.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 139.0655347, lat_deg: 38.5548249, height_m: 13.7, yaw_deg: 227.8, pitch_deg: 2.7,
  fx_px: 1630.0, fy_px: 1630.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 139.0657022, lat_deg: 38.551638, height_m: 17.5, yaw_deg: 258.7, pitch_deg: 1.9,
  fx_px: 2035.2, fy_px: 2035.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 139.0640371, lat_deg: 38.5582639, height_m: 8.4, yaw_deg: 287.0, pitch_deg: 4.7,
  fx_px: 2219.2, fy_px: 2219.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 139.0654553, lat_deg: 38.5557086, height_m: 34.3, yaw_deg: 236.0, pitch_deg: 7.3,
  fx_px: 664.8, fy_px: 664.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 139.0657812, lat_deg: 38.5540514, height_m: 15.3, yaw_deg: 279.2, pitch_deg: 5.6,
  fx_px: 1722.0, fy_px: 1722.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 139.0654495, lat_deg: 38.5559673, height_m: 26.1, yaw_deg: 244.3, pitch_deg: 6.8,
  fx_px: 1560.9, fy_px: 1560.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 139.0634765, lat_deg: 38.5611371, height_m: 13.3, yaw_deg: 226.9, pitch_deg: 7.7,
  fx_px: 729.5, fy_px: 729.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 139.06576, lat_deg: 38.5504362, height_m: 4.0}
- {type: lidar, name: lidar_2, lon_deg: 139.0642061, lat_deg: 38.5508005, height_m: 7.0}
- {type: lidar, name: lidar_3, lon_deg: 139.0656649, lat_deg: 38.5539461, height_m: 7.7}
- {type: lidar, name: lidar_4, lon_deg: 139.0660521, lat_deg: 38.5494512, height_m: 6.3}
- {type: lidar, name: lidar_5, lon_deg: 139.066388, lat_deg: 38.5476757, height_m: 6.6}
- {type: lidar, name: lidar_6, lon_deg: 139.0663912, lat_deg: 38.5474543, height_m: 6.4}
- {type: lidar, name: lidar_7, lon_deg: 139.0664071, lat_deg: 38.547775, height_m: 7.1}
- {type: lidar, name: lidar_8, lon_deg: 139.066232, lat_deg: 38.5484146, height_m: 5.9}
- {type: lidar, name: lidar_9, lon_deg: 139.0662523, lat_deg: 38.5483379, height_m: 4.9}
- {type: lidar, name: lidar_10, lon_deg: 139.0662816, lat_deg: 38.5483821, height_m: 5.9}
- {type: lidar, name: lidar_11, lon_deg: 139.0656948, lat_deg: 38.5535058, height_m: 7.8}
