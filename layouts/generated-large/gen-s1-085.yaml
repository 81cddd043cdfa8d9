# Generated site 85 (seed 1): open harbour, coast facing 260 deg, 19 camera(s) and 7 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-085
description: 'Generated site 85 (seed 1): open harbour, coast facing 260 deg, 19 camera(s) and 7 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -129.2720725, lat_deg: -50.5422775}
land_file: gen-s1-085_land.geojson
domain: {lon_min_deg: -129.2892633, lat_min_deg: -50.5492279, lon_max_deg: -129.2548868, lat_max_deg: -50.5353245}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 242.5
    points:
    - [-129.2672975, -50.5445924]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -129.2677511, lat_deg: -50.5396762, height_m: 20.7, yaw_deg: 232.6, pitch_deg: 2.9,
  fx_px: 664.1, fy_px: 664.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -129.267856, lat_deg: -50.5398531, height_m: 20.1, yaw_deg: 233.0, pitch_deg: 3.2,
  fx_px: 597.6, fy_px: 597.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -129.2671215, lat_deg: -50.5392756, height_m: 20.5, yaw_deg: 232.9, pitch_deg: 3.6,
  fx_px: 645.6, fy_px: 645.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -129.2659791, lat_deg: -50.5440133, height_m: 10.9, yaw_deg: 288.3, pitch_deg: 6.1,
  fx_px: 1344.1, fy_px: 1344.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -129.2656952, lat_deg: -50.5440166, height_m: 10.8, yaw_deg: 275.2, pitch_deg: 5.4,
  fx_px: 1258.8, fy_px: 1258.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -129.2658186, lat_deg: -50.5441559, height_m: 12.9, yaw_deg: 294.1, pitch_deg: 6.1,
  fx_px: 1467.4, fy_px: 1467.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -129.2659557, lat_deg: -50.5441047, height_m: 10.3, yaw_deg: 284.4, pitch_deg: 5.6,
  fx_px: 1277.6, fy_px: 1277.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -129.2663489, lat_deg: -50.543254, height_m: 24.4, yaw_deg: 226.3, pitch_deg: 6.1,
  fx_px: 2633.2, fy_px: 2633.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -129.2659417, lat_deg: -50.5430889, height_m: 25.3, yaw_deg: 243.5, pitch_deg: 6.3,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -129.2657672, lat_deg: -50.5434477, height_m: 23.2, yaw_deg: 229.1, pitch_deg: 5.5,
  fx_px: 2579.0, fy_px: 2579.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -129.2680117, lat_deg: -50.538013, height_m: 13.1, yaw_deg: 274.3, pitch_deg: 8.0,
  fx_px: 2483.9, fy_px: 2483.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -129.2677594, lat_deg: -50.5392191, height_m: 23.3, yaw_deg: 278.6, pitch_deg: 6.5,
  fx_px: 612.0, fy_px: 612.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -129.2669656, lat_deg: -50.5418518, height_m: 32.1, yaw_deg: 291.6, pitch_deg: 4.6,
  fx_px: 671.1, fy_px: 671.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -129.2680482, lat_deg: -50.5389088, height_m: 28.8, yaw_deg: 249.8, pitch_deg: 4.2,
  fx_px: 460.7, fy_px: 460.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -129.2682239, lat_deg: -50.5387141, height_m: 12.3, yaw_deg: 253.6, pitch_deg: 2.3,
  fx_px: 1421.2, fy_px: 1421.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -129.2684963, lat_deg: -50.5374232, height_m: 21.8, yaw_deg: 267.2, pitch_deg: 4.1,
  fx_px: 577.3, fy_px: 577.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -129.2658595, lat_deg: -50.5444468, height_m: 25.8, yaw_deg: 249.7, pitch_deg: 3.9,
  fx_px: 1833.1, fy_px: 1833.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -129.2657181, lat_deg: -50.5466872, height_m: 10.6, yaw_deg: 243.7, pitch_deg: 7.7,
  fx_px: 538.6, fy_px: 538.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -129.2684557, lat_deg: -50.5375563, height_m: 30.6, yaw_deg: 273.2, pitch_deg: 5.0,
  fx_px: 539.2, fy_px: 539.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -129.2685422, lat_deg: -50.5447286, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: -129.268423, lat_deg: -50.5446782, height_m: 6.3}
- {type: lidar, name: lidar_3, lon_deg: -129.2657288, lat_deg: -50.544968, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: -129.265235, lat_deg: -50.5453052, height_m: 4.7}
- {type: lidar, name: lidar_5, lon_deg: -129.2669296, lat_deg: -50.5420377, height_m: 4.6}
- {type: lidar, name: lidar_6, lon_deg: -129.2670358, lat_deg: -50.5417388, height_m: 4.3}
- {type: lidar, name: lidar_7, lon_deg: -129.2662981, lat_deg: -50.5437449, height_m: 4.1}
