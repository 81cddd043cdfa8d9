# Generated site 10 (seed 1): basin harbour, coast facing 107 deg, 24 camera(s) and 9 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-010
description: 'Generated site 10 (seed 1): basin harbour, coast facing 107 deg, 24 camera(s) and 9 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -113.8041209, lat_deg: -19.7698517}
land_file: gen-s1-010_land.geojson
domain: {lon_min_deg: -113.8140905, lat_min_deg: -19.7779874, lon_max_deg: -113.7941524, lat_max_deg: -19.7617153}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 319.8
    points:
    - [-113.8050689, -19.7721181]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -113.8061829, lat_deg: -19.7691672, height_m: 22.3, yaw_deg: 85.0, pitch_deg: 6.5,
  fx_px: 1680.9, fy_px: 1680.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -113.8062139, lat_deg: -19.7694454, height_m: 24.5, yaw_deg: 93.9, pitch_deg: 6.1,
  fx_px: 1700.0, fy_px: 1700.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -113.8064685, lat_deg: -19.7690705, height_m: 19.6, yaw_deg: 79.1, pitch_deg: 6.4,
  fx_px: 1421.9, fy_px: 1421.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -113.8064423, lat_deg: -19.7693885, height_m: 24.2, yaw_deg: 75.5, pitch_deg: 6.2,
  fx_px: 1758.9, fy_px: 1758.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -113.8073994, lat_deg: -19.7739031, height_m: 25.4, yaw_deg: 101.1, pitch_deg: 2.8,
  fx_px: 452.6, fy_px: 452.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -113.8076628, lat_deg: -19.7739981, height_m: 24.1, yaw_deg: 121.6, pitch_deg: 3.8,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -113.8073319, lat_deg: -19.7739659, height_m: 27.4, yaw_deg: 115.2, pitch_deg: 1.9,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -113.807411, lat_deg: -19.7737321, height_m: 34.0, yaw_deg: 81.1, pitch_deg: 6.0,
  fx_px: 1541.0, fy_px: 1541.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -113.8074156, lat_deg: -19.7738064, height_m: 35.0, yaw_deg: 89.4, pitch_deg: 6.0,
  fx_px: 1284.9, fy_px: 1284.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -113.8064901, lat_deg: -19.7709689, height_m: 28.6, yaw_deg: 93.6, pitch_deg: 3.8,
  fx_px: 681.2, fy_px: 681.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -113.8067826, lat_deg: -19.7707555, height_m: 27.0, yaw_deg: 94.4, pitch_deg: 4.5,
  fx_px: 624.4, fy_px: 624.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -113.8074046, lat_deg: -19.7740627, height_m: 15.7, yaw_deg: 135.7, pitch_deg: 3.4,
  fx_px: 500.7, fy_px: 500.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -113.805455, lat_deg: -19.7675757, height_m: 34.5, yaw_deg: 84.7, pitch_deg: 6.5,
  fx_px: 636.7, fy_px: 636.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -113.8059452, lat_deg: -19.7685422, height_m: 25.5, yaw_deg: 133.0, pitch_deg: 3.8,
  fx_px: 683.3, fy_px: 683.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -113.8047377, lat_deg: -19.765945, height_m: 16.8, yaw_deg: 122.9, pitch_deg: 5.7,
  fx_px: 573.9, fy_px: 573.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -113.8041619, lat_deg: -19.7642725, height_m: 20.9, yaw_deg: 95.1, pitch_deg: 2.1,
  fx_px: 2321.0, fy_px: 2321.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -113.8074234, lat_deg: -19.7735254, height_m: 18.6, yaw_deg: 110.4, pitch_deg: 3.5,
  fx_px: 573.6, fy_px: 573.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -113.806611, lat_deg: -19.771143, height_m: 28.4, yaw_deg: 127.2, pitch_deg: 6.0,
  fx_px: 2191.1, fy_px: 2191.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -113.8058567, lat_deg: -19.7681056, height_m: 20.2, yaw_deg: 135.8, pitch_deg: 7.1,
  fx_px: 1928.0, fy_px: 1928.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -113.8059089, lat_deg: -19.7683126, height_m: 21.3, yaw_deg: 78.7, pitch_deg: 3.2,
  fx_px: 1331.4, fy_px: 1331.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -113.8059879, lat_deg: -19.768738, height_m: 16.3, yaw_deg: 141.4, pitch_deg: 6.6,
  fx_px: 477.0, fy_px: 477.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -113.8063597, lat_deg: -19.7707234, height_m: 16.3, yaw_deg: 101.1, pitch_deg: 7.2,
  fx_px: 1697.2, fy_px: 1697.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -113.8063768, lat_deg: -19.7705215, height_m: 28.8, yaw_deg: 75.5, pitch_deg: 3.4,
  fx_px: 1677.4, fy_px: 1677.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -113.8073638, lat_deg: -19.7741464, height_m: 24.1, yaw_deg: 124.8, pitch_deg: 6.2,
  fx_px: 704.7, fy_px: 704.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -113.8027197, lat_deg: -19.7716273, height_m: 6.1}
- {type: lidar, name: lidar_2, lon_deg: -113.8025782, lat_deg: -19.771066, height_m: 7.6}
- {type: lidar, name: lidar_3, lon_deg: -113.8062622, lat_deg: -19.7703743, height_m: 5.0}
- {type: lidar, name: lidar_4, lon_deg: -113.8075121, lat_deg: -19.7748064, height_m: 7.0}
- {type: lidar, name: lidar_5, lon_deg: -113.807463, lat_deg: -19.7746234, height_m: 6.2}
- {type: lidar, name: lidar_6, lon_deg: -113.8061351, lat_deg: -19.7696765, height_m: 5.1}
- {type: lidar, name: lidar_7, lon_deg: -113.8073117, lat_deg: -19.7740465, height_m: 6.1}
- {type: lidar, name: lidar_8, lon_deg: -113.8076824, lat_deg: -19.7740183, height_m: 6.2}
- {type: lidar, name: lidar_9, lon_deg: -113.8070407, lat_deg: -19.772287, height_m: 4.6}
