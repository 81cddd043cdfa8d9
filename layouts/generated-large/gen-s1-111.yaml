# Generated site 111 (seed 1): open harbour, coast facing 178 deg, 21 camera(s) and 11 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-111
description: 'Generated site 111 (seed 1): open harbour, coast facing 178 deg, 21 camera(s) and 11 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -11.4076493, lat_deg: -4.4689876}
land_file: gen-s1-111_land.geojson
domain: {lon_min_deg: -11.418622, lat_min_deg: -4.4783168, lon_max_deg: -11.3966769, lat_max_deg: -4.4596583}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 208.5
    points:
    - [-11.4090549, -4.4668422]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -11.4024192, lat_deg: -4.4655196, height_m: 15.6, yaw_deg: 184.3, pitch_deg: 1.2,
  fx_px: 1594.7, fy_px: 1594.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -11.402354, lat_deg: -4.4652443, height_m: 13.4, yaw_deg: 192.0, pitch_deg: 1.0,
  fx_px: 1373.1, fy_px: 1373.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -11.4019771, lat_deg: -4.4655373, height_m: 15.0, yaw_deg: 204.1, pitch_deg: 1.0,
  fx_px: 1631.5, fy_px: 1631.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -11.4082361, lat_deg: -4.466213, height_m: 18.6, yaw_deg: 193.9, pitch_deg: 1.2,
  fx_px: 1555.5, fy_px: 1555.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -11.4081896, lat_deg: -4.4661381, height_m: 16.8, yaw_deg: 189.3, pitch_deg: 1.0,
  fx_px: 1762.0, fy_px: 1762.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -11.4065586, lat_deg: -4.4657494, height_m: 26.8, yaw_deg: 184.3, pitch_deg: 4.7,
  fx_px: 542.2, fy_px: 542.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -11.4065174, lat_deg: -4.4657071, height_m: 26.0, yaw_deg: 175.4, pitch_deg: 5.7,
  fx_px: 543.1, fy_px: 543.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -11.406766, lat_deg: -4.4655914, height_m: 28.4, yaw_deg: 191.1, pitch_deg: 5.5,
  fx_px: 460.9, fy_px: 460.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -11.406745, lat_deg: -4.4656433, height_m: 28.2, yaw_deg: 184.8, pitch_deg: 4.3,
  fx_px: 642.7, fy_px: 642.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -11.4084808, lat_deg: -4.466325, height_m: 12.6, yaw_deg: 170.0, pitch_deg: 5.2,
  fx_px: 495.4, fy_px: 495.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -11.407507, lat_deg: -4.4661402, height_m: 24.3, yaw_deg: 162.1, pitch_deg: 4.4,
  fx_px: 1339.7, fy_px: 1339.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -11.4015745, lat_deg: -4.4657541, height_m: 28.6, yaw_deg: 190.7, pitch_deg: 2.5,
  fx_px: 482.5, fy_px: 482.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -11.4126481, lat_deg: -4.4653353, height_m: 25.1, yaw_deg: 166.8, pitch_deg: 2.2,
  fx_px: 456.0, fy_px: 456.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -11.4056207, lat_deg: -4.4654984, height_m: 34.1, yaw_deg: 157.3, pitch_deg: 3.4,
  fx_px: 681.5, fy_px: 681.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -11.4070117, lat_deg: -4.4658884, height_m: 9.1, yaw_deg: 208.9, pitch_deg: 1.3,
  fx_px: 495.1, fy_px: 495.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -11.4134479, lat_deg: -4.4655166, height_m: 22.0, yaw_deg: 194.2, pitch_deg: 2.0,
  fx_px: 1463.2, fy_px: 1463.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -11.4078647, lat_deg: -4.4661502, height_m: 18.2, yaw_deg: 198.3, pitch_deg: 5.0,
  fx_px: 2055.1, fy_px: 2055.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -11.4139403, lat_deg: -4.4657185, height_m: 31.1, yaw_deg: 180.8, pitch_deg: 7.6,
  fx_px: 681.3, fy_px: 681.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -11.4016352, lat_deg: -4.4657608, height_m: 24.2, yaw_deg: 192.2, pitch_deg: 3.3,
  fx_px: 1624.5, fy_px: 1624.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -11.402037, lat_deg: -4.4657078, height_m: 28.0, yaw_deg: 151.3, pitch_deg: 4.2,
  fx_px: 2080.2, fy_px: 2080.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -11.4069204, lat_deg: -4.4658715, height_m: 28.3, yaw_deg: 152.5, pitch_deg: 5.7,
  fx_px: 1821.3, fy_px: 1821.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -11.4090413, lat_deg: -4.4673436, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: -11.4085312, lat_deg: -4.4662085, height_m: 5.1}
- {type: lidar, name: lidar_3, lon_deg: -11.4099405, lat_deg: -4.4660227, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: -11.4099655, lat_deg: -4.4660157, height_m: 6.4}
- {type: lidar, name: lidar_5, lon_deg: -11.4098274, lat_deg: -4.466011, height_m: 5.9}
- {type: lidar, name: lidar_6, lon_deg: -11.4107324, lat_deg: -4.4657536, height_m: 7.8}
- {type: lidar, name: lidar_7, lon_deg: -11.4125485, lat_deg: -4.4653825, height_m: 7.4}
- {type: lidar, name: lidar_8, lon_deg: -11.4083191, lat_deg: -4.4663424, height_m: 7.4}
- {type: lidar, name: lidar_9, lon_deg: -11.4074564, lat_deg: -4.4661232, height_m: 6.3}
- {type: lidar, name: lidar_10, lon_deg: -11.409696, lat_deg: -4.4660726, height_m: 6.3}
- {type: lidar, name: lidar_11, lon_deg: -11.4094762, lat_deg: -4.4657352, height_m: 6.0}
