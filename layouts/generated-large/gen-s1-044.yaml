# Generated site 44 (seed 1): open harbour, coast facing 104 deg, 25 camera(s) and 12 LiDAR(s) (8 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-044
description: 'Generated site 44 (seed 1): open harbour, coast facing 104 deg, 25 camera(s) and 12 LiDAR(s) (8 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -44.1049252, lat_deg: 51.217985}
land_file: gen-s1-044_land.geojson
domain: {lon_min_deg: -44.1230947, lat_min_deg: 51.2092994, lon_max_deg: -44.0867489, lat_max_deg: 51.2266679}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 238.2
    points:
    - [-44.1089327, 51.2157118]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -44.1119803, lat_deg: 51.2123979, height_m: 23.7, yaw_deg: 86.0, pitch_deg: 3.9,
  fx_px: 482.2, fy_px: 482.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -44.111978, lat_deg: 51.2123081, height_m: 22.8, yaw_deg: 81.0, pitch_deg: 4.2,
  fx_px: 451.9, fy_px: 451.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -44.1093009, lat_deg: 51.2213638, height_m: 32.2, yaw_deg: 78.5, pitch_deg: 3.1,
  fx_px: 1816.1, fy_px: 1816.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -44.1091823, lat_deg: 51.2215254, height_m: 29.8, yaw_deg: 83.2, pitch_deg: 3.6,
  fx_px: 2258.0, fy_px: 2258.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -44.1094284, lat_deg: 51.2231773, height_m: 27.6, yaw_deg: 114.0, pitch_deg: 1.1,
  fx_px: 1520.6, fy_px: 1520.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -44.1093346, lat_deg: 51.2232967, height_m: 27.2, yaw_deg: 103.7, pitch_deg: 1.0,
  fx_px: 1326.3, fy_px: 1326.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -44.1097003, lat_deg: 51.220467, height_m: 25.8, yaw_deg: 126.3, pitch_deg: 7.6,
  fx_px: 2105.7, fy_px: 2105.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -44.1096964, lat_deg: 51.2202907, height_m: 26.3, yaw_deg: 122.7, pitch_deg: 7.7,
  fx_px: 2186.2, fy_px: 2186.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -44.1085689, lat_deg: 51.2244075, height_m: 29.2, yaw_deg: 130.8, pitch_deg: 6.2,
  fx_px: 1334.4, fy_px: 1334.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -44.1088547, lat_deg: 51.2243257, height_m: 28.6, yaw_deg: 132.6, pitch_deg: 6.1,
  fx_px: 1240.7, fy_px: 1240.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -44.1093057, lat_deg: 51.2244116, height_m: 31.1, yaw_deg: 128.7, pitch_deg: 6.0,
  fx_px: 1439.5, fy_px: 1439.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -44.1103772, lat_deg: 51.215872, height_m: 23.0, yaw_deg: 98.5, pitch_deg: 5.8,
  fx_px: 2251.4, fy_px: 2251.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -44.1091421, lat_deg: 51.2235117, height_m: 17.3, yaw_deg: 104.5, pitch_deg: 2.1,
  fx_px: 2411.8, fy_px: 2411.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -44.1110172, lat_deg: 51.2150277, height_m: 11.7, yaw_deg: 95.8, pitch_deg: 6.3,
  fx_px: 701.5, fy_px: 701.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -44.1102975, lat_deg: 51.2185021, height_m: 26.6, yaw_deg: 126.7, pitch_deg: 2.9,
  fx_px: 1398.6, fy_px: 1398.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -44.1101083, lat_deg: 51.2190797, height_m: 23.7, yaw_deg: 137.5, pitch_deg: 4.2,
  fx_px: 1358.5, fy_px: 1358.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -44.1094089, lat_deg: 51.2221624, height_m: 19.1, yaw_deg: 76.2, pitch_deg: 2.6,
  fx_px: 579.8, fy_px: 579.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -44.1099111, lat_deg: 51.2172588, height_m: 15.8, yaw_deg: 86.3, pitch_deg: 1.6,
  fx_px: 464.4, fy_px: 464.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -44.1097644, lat_deg: 51.2202704, height_m: 29.9, yaw_deg: 98.5, pitch_deg: 6.6,
  fx_px: 500.2, fy_px: 500.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -44.1111293, lat_deg: 51.2142482, height_m: 23.1, yaw_deg: 120.1, pitch_deg: 6.3,
  fx_px: 1885.6, fy_px: 1885.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -44.1102208, lat_deg: 51.2194212, height_m: 9.4, yaw_deg: 70.9, pitch_deg: 7.1,
  fx_px: 1945.0, fy_px: 1945.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -44.109116, lat_deg: 51.2234467, height_m: 25.1, yaw_deg: 92.1, pitch_deg: 4.3,
  fx_px: 1672.2, fy_px: 1672.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -44.1093864, lat_deg: 51.2220352, height_m: 17.7, yaw_deg: 132.7, pitch_deg: 5.0,
  fx_px: 2112.1, fy_px: 2112.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -44.1093342, lat_deg: 51.2220241, height_m: 24.7, yaw_deg: 102.3, pitch_deg: 4.5,
  fx_px: 1633.8, fy_px: 1633.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -44.1095876, lat_deg: 51.2204771, height_m: 25.1, yaw_deg: 102.8, pitch_deg: 4.7,
  fx_px: 1784.6, fy_px: 1784.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -44.1100886, lat_deg: 51.2164485, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -44.1077498, lat_deg: 51.2155268, height_m: 5.4}
- {type: lidar, name: lidar_3, lon_deg: -44.1100022, lat_deg: 51.2194273, height_m: 5.6}
- {type: lidar, name: lidar_4, lon_deg: -44.1116025, lat_deg: 51.2127918, height_m: 7.4}
- {type: lidar, name: lidar_5, lon_deg: -44.1125263, lat_deg: 51.2129655, height_m: 6.6}
- {type: lidar, name: lidar_6, lon_deg: -44.1099628, lat_deg: 51.2166208, height_m: 4.2}
- {type: lidar, name: lidar_7, lon_deg: -44.1110479, lat_deg: 51.2145309, height_m: 4.4}
- {type: lidar, name: lidar_8, lon_deg: -44.1114815, lat_deg: 51.2143909, height_m: 4.0}
- {type: lidar, name: lidar_9, lon_deg: -44.1111933, lat_deg: 51.2138113, height_m: 7.3}
- {type: lidar, name: lidar_10, lon_deg: -44.1100475, lat_deg: 51.2184229, height_m: 4.8}
- {type: lidar, name: lidar_11, lon_deg: -44.1112838, lat_deg: 51.2136626, height_m: 6.6}
- {type: lidar, name: lidar_12, lon_deg: -44.1112651, lat_deg: 51.213773, height_m: 5.9}
