# Generated site 17 (seed 1): open harbour, coast facing 228 deg, 20 camera(s) and 9 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-017
description: 'Generated site 17 (seed 1): open harbour, coast facing 228 deg, 20 camera(s) and 9 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -65.2075052, lat_deg: 23.8551519}
land_file: gen-s1-017_land.geojson
domain: {lon_min_deg: -65.2165247, lat_min_deg: 23.848745, lon_max_deg: -65.1984848, lat_max_deg: 23.8615583}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 253.3
    points:
    - [-65.208421, 23.857399]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -65.2071052, lat_deg: 23.8576639, height_m: 25.7, yaw_deg: 262.2, pitch_deg: 4.0,
  fx_px: 704.2, fy_px: 704.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -65.2070555, lat_deg: 23.8579995, height_m: 26.0, yaw_deg: 249.5, pitch_deg: 4.2,
  fx_px: 600.5, fy_px: 600.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -65.2068181, lat_deg: 23.8577838, height_m: 26.7, yaw_deg: 254.6, pitch_deg: 4.7,
  fx_px: 623.4, fy_px: 623.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -65.2072096, lat_deg: 23.8576052, height_m: 27.5, yaw_deg: 249.8, pitch_deg: 3.6,
  fx_px: 593.4, fy_px: 593.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -65.2060051, lat_deg: 23.8556189, height_m: 26.9, yaw_deg: 259.3, pitch_deg: 5.5,
  fx_px: 1641.5, fy_px: 1641.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -65.2058292, lat_deg: 23.8555981, height_m: 28.7, yaw_deg: 244.1, pitch_deg: 4.9,
  fx_px: 1492.2, fy_px: 1492.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -65.2054899, lat_deg: 23.855648, height_m: 24.7, yaw_deg: 244.8, pitch_deg: 6.3,
  fx_px: 1497.2, fy_px: 1497.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -65.2059528, lat_deg: 23.855542, height_m: 26.5, yaw_deg: 254.0, pitch_deg: 5.0,
  fx_px: 1924.7, fy_px: 1924.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -65.2103925, lat_deg: 23.8609719, height_m: 22.1, yaw_deg: 215.0, pitch_deg: 1.0,
  fx_px: 739.7, fy_px: 739.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -65.2103699, lat_deg: 23.8609713, height_m: 22.6, yaw_deg: 218.6, pitch_deg: 1.0,
  fx_px: 1206.5, fy_px: 1206.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -65.2040414, lat_deg: 23.8537546, height_m: 10.5, yaw_deg: 256.5, pitch_deg: 4.8,
  fx_px: 637.5, fy_px: 637.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -65.2093804, lat_deg: 23.8605211, height_m: 23.9, yaw_deg: 262.5, pitch_deg: 6.2,
  fx_px: 1468.2, fy_px: 1468.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -65.209346, lat_deg: 23.8604442, height_m: 16.7, yaw_deg: 230.5, pitch_deg: 4.4,
  fx_px: 478.7, fy_px: 478.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -65.2037917, lat_deg: 23.8535964, height_m: 32.0, yaw_deg: 205.1, pitch_deg: 3.1,
  fx_px: 1809.7, fy_px: 1809.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -65.2061928, lat_deg: 23.8555791, height_m: 33.0, yaw_deg: 260.7, pitch_deg: 7.4,
  fx_px: 1587.6, fy_px: 1587.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -65.2085632, lat_deg: 23.859681, height_m: 31.6, yaw_deg: 252.3, pitch_deg: 6.9,
  fx_px: 2527.2, fy_px: 2527.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -65.2084143, lat_deg: 23.8595705, height_m: 12.5, yaw_deg: 198.6, pitch_deg: 6.1,
  fx_px: 1737.0, fy_px: 1737.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -65.2088379, lat_deg: 23.8600051, height_m: 31.9, yaw_deg: 262.8, pitch_deg: 3.5,
  fx_px: 1263.0, fy_px: 1263.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -65.2041106, lat_deg: 23.8538106, height_m: 20.2, yaw_deg: 244.3, pitch_deg: 7.3,
  fx_px: 1690.4, fy_px: 1690.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -65.2063421, lat_deg: 23.8559372, height_m: 17.0, yaw_deg: 230.7, pitch_deg: 7.7,
  fx_px: 1479.0, fy_px: 1479.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -65.2071982, lat_deg: 23.8576737, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: -65.2091571, lat_deg: 23.8567974, height_m: 6.0}
- {type: lidar, name: lidar_3, lon_deg: -65.2071494, lat_deg: 23.8574864, height_m: 5.6}
- {type: lidar, name: lidar_4, lon_deg: -65.2070296, lat_deg: 23.8576145, height_m: 4.8}
- {type: lidar, name: lidar_5, lon_deg: -65.207117, lat_deg: 23.857375, height_m: 5.0}
- {type: lidar, name: lidar_6, lon_deg: -65.20714, lat_deg: 23.8574088, height_m: 5.2}
- {type: lidar, name: lidar_7, lon_deg: -65.2077903, lat_deg: 23.8582228, height_m: 6.5}
- {type: lidar, name: lidar_8, lon_deg: -65.2068326, lat_deg: 23.8565783, height_m: 7.0}
- {type: lidar, name: lidar_9, lon_deg: -65.2067584, lat_deg: 23.8563748, height_m: 4.8}
