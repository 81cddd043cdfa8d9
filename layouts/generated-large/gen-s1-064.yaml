# Generated site 64 (seed 1): open harbour, coast facing 8 deg, 14 camera(s) and 8 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-064
description: 'Generated site 64 (seed 1): open harbour, coast facing 8 deg, 14 camera(s) and 8 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -67.2590337, lat_deg: 31.5539011}
land_file: gen-s1-064_land.geojson
domain: {lon_min_deg: -67.2717274, lat_min_deg: 31.5440681, lon_max_deg: -67.2463374, lat_max_deg: 31.5637327}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 267.5
    points:
    - [-67.2640059, 31.5536554]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -67.2561441, lat_deg: 31.5512712, height_m: 24.4, yaw_deg: 355.4, pitch_deg: 7.1,
  fx_px: 500.0, fy_px: 500.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -67.2560928, lat_deg: 31.5509826, height_m: 23.7, yaw_deg: 352.1, pitch_deg: 7.4,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -67.2564682, lat_deg: 31.5511564, height_m: 26.6, yaw_deg: 355.0, pitch_deg: 7.4,
  fx_px: 448.4, fy_px: 448.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -67.2549251, lat_deg: 31.5508491, height_m: 16.8, yaw_deg: 347.4, pitch_deg: 6.7,
  fx_px: 711.4, fy_px: 711.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -67.2545276, lat_deg: 31.5504894, height_m: 17.6, yaw_deg: 345.7, pitch_deg: 5.7,
  fx_px: 1231.2, fy_px: 1231.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -67.2549095, lat_deg: 31.5504568, height_m: 18.6, yaw_deg: 338.0, pitch_deg: 7.4,
  fx_px: 1155.2, fy_px: 1155.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -67.2632353, lat_deg: 31.5524383, height_m: 15.7, yaw_deg: 36.5, pitch_deg: 6.8,
  fx_px: 1985.8, fy_px: 1985.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -67.2572564, lat_deg: 31.5517061, height_m: 23.8, yaw_deg: 350.0, pitch_deg: 7.8,
  fx_px: 497.4, fy_px: 497.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -67.2657206, lat_deg: 31.552467, height_m: 27.8, yaw_deg: 40.2, pitch_deg: 8.0,
  fx_px: 496.0, fy_px: 496.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -67.2601274, lat_deg: 31.5522662, height_m: 29.3, yaw_deg: 2.7, pitch_deg: 6.5,
  fx_px: 534.3, fy_px: 534.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -67.2667345, lat_deg: 31.5524016, height_m: 28.8, yaw_deg: 28.4, pitch_deg: 2.0,
  fx_px: 562.6, fy_px: 562.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -67.2663683, lat_deg: 31.5524064, height_m: 11.4, yaw_deg: 335.3, pitch_deg: 1.8,
  fx_px: 619.2, fy_px: 619.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -67.2644844, lat_deg: 31.5524406, height_m: 20.2, yaw_deg: 38.2, pitch_deg: 4.0,
  fx_px: 2040.8, fy_px: 2040.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -67.2535734, lat_deg: 31.5505753, height_m: 9.6, yaw_deg: 355.6, pitch_deg: 6.1,
  fx_px: 572.5, fy_px: 572.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -67.2638429, lat_deg: 31.5546787, height_m: 8.0}
- {type: lidar, name: lidar_2, lon_deg: -67.2638415, lat_deg: 31.5546847, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: -67.2638036, lat_deg: 31.5546234, height_m: 8.0}
- {type: lidar, name: lidar_4, lon_deg: -67.2639166, lat_deg: 31.5545597, height_m: 8.0}
- {type: lidar, name: lidar_5, lon_deg: -67.2648135, lat_deg: 31.5525891, height_m: 4.4}
- {type: lidar, name: lidar_6, lon_deg: -67.2648174, lat_deg: 31.5525957, height_m: 5.7}
- {type: lidar, name: lidar_7, lon_deg: -67.2641087, lat_deg: 31.5525127, height_m: 4.2}
- {type: lidar, name: lidar_8, lon_deg: -67.2610844, lat_deg: 31.5526695, height_m: 7.3}
