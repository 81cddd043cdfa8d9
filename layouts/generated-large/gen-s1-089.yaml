# Generated site 89 (seed 1): basin harbour, coast facing 87 deg, 21 camera(s) and 9 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-089
description: 'Generated site 89 (seed 1): basin harbour, coast facing 87 deg, 21 camera(s) and 9 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -82.366809, lat_deg: 10.159995}
land_file: gen-s1-089_land.geojson
domain: {lon_min_deg: -82.3773541, lat_min_deg: 10.1501073, lon_max_deg: -82.3562632, lat_max_deg: 10.1698822}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 298.2
    points:
    - [-82.3692088, 10.1627296]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -82.3701854, lat_deg: 10.1604111, height_m: 25.8, yaw_deg: 117.7, pitch_deg: 2.5,
  fx_px: 2311.5, fy_px: 2311.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -82.3701448, lat_deg: 10.1606972, height_m: 23.4, yaw_deg: 119.4, pitch_deg: 2.6,
  fx_px: 2040.0, fy_px: 2040.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -82.3704919, lat_deg: 10.160731, height_m: 28.7, yaw_deg: 117.8, pitch_deg: 2.8,
  fx_px: 1943.4, fy_px: 1943.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -82.3700783, lat_deg: 10.1664217, height_m: 21.9, yaw_deg: 73.0, pitch_deg: 1.5,
  fx_px: 1526.5, fy_px: 1526.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -82.3701364, lat_deg: 10.1663467, height_m: 20.2, yaw_deg: 78.4, pitch_deg: 1.5,
  fx_px: 1711.2, fy_px: 1711.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -82.3702126, lat_deg: 10.1661436, height_m: 24.0, yaw_deg: 77.8, pitch_deg: 2.0,
  fx_px: 1563.2, fy_px: 1563.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -82.3694165, lat_deg: 10.1541953, height_m: 11.9, yaw_deg: 116.2, pitch_deg: 6.7,
  fx_px: 574.5, fy_px: 574.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -82.3696335, lat_deg: 10.1539329, height_m: 10.9, yaw_deg: 110.8, pitch_deg: 5.8,
  fx_px: 663.3, fy_px: 663.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -82.370231, lat_deg: 10.1611935, height_m: 14.7, yaw_deg: 84.6, pitch_deg: 2.2,
  fx_px: 2108.4, fy_px: 2108.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -82.3706168, lat_deg: 10.1610327, height_m: 16.1, yaw_deg: 75.9, pitch_deg: 2.8,
  fx_px: 2264.2, fy_px: 2264.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -82.370017, lat_deg: 10.1590718, height_m: 24.7, yaw_deg: 86.3, pitch_deg: 3.8,
  fx_px: 698.0, fy_px: 698.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -82.3701301, lat_deg: 10.1653112, height_m: 13.2, yaw_deg: 62.1, pitch_deg: 1.6,
  fx_px: 1999.4, fy_px: 1999.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -82.3704983, lat_deg: 10.1631126, height_m: 30.7, yaw_deg: 67.9, pitch_deg: 7.2,
  fx_px: 500.3, fy_px: 500.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -82.3704542, lat_deg: 10.1633839, height_m: 22.3, yaw_deg: 59.0, pitch_deg: 7.8,
  fx_px: 462.7, fy_px: 462.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -82.3701338, lat_deg: 10.1648431, height_m: 25.3, yaw_deg: 77.2, pitch_deg: 6.5,
  fx_px: 1909.6, fy_px: 1909.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -82.370243, lat_deg: 10.1610253, height_m: 24.6, yaw_deg: 58.1, pitch_deg: 3.5,
  fx_px: 697.9, fy_px: 697.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -82.3701232, lat_deg: 10.1644736, height_m: 9.8, yaw_deg: 79.9, pitch_deg: 1.3,
  fx_px: 2114.9, fy_px: 2114.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -82.3701268, lat_deg: 10.1659072, height_m: 17.4, yaw_deg: 107.1, pitch_deg: 3.8,
  fx_px: 1150.9, fy_px: 1150.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -82.3699484, lat_deg: 10.1583919, height_m: 31.6, yaw_deg: 85.4, pitch_deg: 2.9,
  fx_px: 1608.9, fy_px: 1608.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -82.3706266, lat_deg: 10.1630257, height_m: 28.6, yaw_deg: 72.3, pitch_deg: 3.1,
  fx_px: 758.8, fy_px: 758.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -82.3702651, lat_deg: 10.1612641, height_m: 33.1, yaw_deg: 61.5, pitch_deg: 2.6,
  fx_px: 625.3, fy_px: 625.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -82.3676534, lat_deg: 10.1638982, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: -82.3677202, lat_deg: 10.1645648, height_m: 7.8}
- {type: lidar, name: lidar_3, lon_deg: -82.3700081, lat_deg: 10.1654945, height_m: 5.4}
- {type: lidar, name: lidar_4, lon_deg: -82.3700211, lat_deg: 10.1653028, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: -82.3700536, lat_deg: 10.1603793, height_m: 7.1}
- {type: lidar, name: lidar_6, lon_deg: -82.3699959, lat_deg: 10.1604541, height_m: 7.2}
- {type: lidar, name: lidar_7, lon_deg: -82.3700086, lat_deg: 10.1602877, height_m: 7.2}
- {type: lidar, name: lidar_8, lon_deg: -82.3703824, lat_deg: 10.162063, height_m: 6.4}
- {type: lidar, name: lidar_9, lon_deg: -82.3704613, lat_deg: 10.1631413, height_m: 6.2}
