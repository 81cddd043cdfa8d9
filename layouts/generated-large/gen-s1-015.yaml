# Generated site 15 (seed 1): basin harbour, coast facing 262 deg, 25 camera(s) and 14 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-015
description: 'Generated site 15 (seed 1): basin harbour, coast facing 262 deg, 25 camera(s) and 14 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 47.6362649, lat_deg: 26.5067235}
land_file: gen-s1-015_land.geojson
domain: {lon_min_deg: 47.6233212, lat_min_deg: 26.49754, lon_max_deg: 47.6492106, lat_max_deg: 26.5159057}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 313.3
    points:
    - [47.6368516, 26.5106394]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 47.6394, lat_deg: 26.5059198, height_m: 17.4, yaw_deg: 293.1, pitch_deg: 6.4,
  fx_px: 535.8, fy_px: 535.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 47.6394976, lat_deg: 26.5063354, height_m: 15.3, yaw_deg: 288.3, pitch_deg: 7.1,
  fx_px: 523.0, fy_px: 523.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 47.6395442, lat_deg: 26.5058783, height_m: 14.6, yaw_deg: 295.3, pitch_deg: 5.7,
  fx_px: 540.5, fy_px: 540.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 47.6384274, lat_deg: 26.5122508, height_m: 29.7, yaw_deg: 286.9, pitch_deg: 3.8,
  fx_px: 744.3, fy_px: 744.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 47.6385773, lat_deg: 26.5122703, height_m: 32.4, yaw_deg: 272.2, pitch_deg: 2.9,
  fx_px: 684.4, fy_px: 684.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 47.6384452, lat_deg: 26.5123013, height_m: 27.1, yaw_deg: 294.0, pitch_deg: 3.9,
  fx_px: 1170.0, fy_px: 1170.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 47.6385103, lat_deg: 26.5122233, height_m: 28.0, yaw_deg: 284.4, pitch_deg: 4.0,
  fx_px: 1280.7, fy_px: 1280.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 47.6384204, lat_deg: 26.512677, height_m: 23.0, yaw_deg: 291.6, pitch_deg: 4.4,
  fx_px: 1224.4, fy_px: 1224.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 47.6382566, lat_deg: 26.5127565, height_m: 25.4, yaw_deg: 274.7, pitch_deg: 5.0,
  fx_px: 740.4, fy_px: 740.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 47.6384441, lat_deg: 26.5128443, height_m: 25.0, yaw_deg: 295.8, pitch_deg: 4.0,
  fx_px: 1202.4, fy_px: 1202.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 47.6397412, lat_deg: 26.5046052, height_m: 26.9, yaw_deg: 288.7, pitch_deg: 4.4,
  fx_px: 1484.7, fy_px: 1484.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 47.6397104, lat_deg: 26.5044816, height_m: 27.8, yaw_deg: 286.1, pitch_deg: 3.6,
  fx_px: 1272.3, fy_px: 1272.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 47.639772, lat_deg: 26.5043867, height_m: 30.1, yaw_deg: 252.6, pitch_deg: 1.8,
  fx_px: 1151.4, fy_px: 1151.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 47.6390076, lat_deg: 26.5079778, height_m: 17.2, yaw_deg: 266.5, pitch_deg: 3.8,
  fx_px: 1756.2, fy_px: 1756.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 47.6381488, lat_deg: 26.5137246, height_m: 21.3, yaw_deg: 283.9, pitch_deg: 4.1,
  fx_px: 2347.7, fy_px: 2347.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 47.640381, lat_deg: 26.5015762, height_m: 14.2, yaw_deg: 245.6, pitch_deg: 7.9,
  fx_px: 1799.0, fy_px: 1799.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 47.6393054, lat_deg: 26.5060122, height_m: 24.2, yaw_deg: 280.8, pitch_deg: 3.6,
  fx_px: 1724.9, fy_px: 1724.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 47.6404053, lat_deg: 26.5025585, height_m: 23.7, yaw_deg: 272.5, pitch_deg: 6.8,
  fx_px: 516.0, fy_px: 516.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 47.6389049, lat_deg: 26.5086421, height_m: 16.4, yaw_deg: 251.3, pitch_deg: 4.9,
  fx_px: 1877.5, fy_px: 1877.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 47.6385705, lat_deg: 26.5112443, height_m: 25.2, yaw_deg: 238.3, pitch_deg: 1.5,
  fx_px: 2266.8, fy_px: 2266.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 47.639142, lat_deg: 26.5080109, height_m: 14.8, yaw_deg: 261.3, pitch_deg: 6.4,
  fx_px: 2343.6, fy_px: 2343.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 47.6391836, lat_deg: 26.5078589, height_m: 18.0, yaw_deg: 280.3, pitch_deg: 2.1,
  fx_px: 2011.3, fy_px: 2011.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 47.6402997, lat_deg: 26.5016477, height_m: 12.5, yaw_deg: 292.2, pitch_deg: 2.2,
  fx_px: 684.3, fy_px: 684.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 47.6403643, lat_deg: 26.501814, height_m: 8.1, yaw_deg: 284.3, pitch_deg: 6.5,
  fx_px: 677.9, fy_px: 677.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 47.6381968, lat_deg: 26.5132873, height_m: 10.5, yaw_deg: 281.5, pitch_deg: 5.7,
  fx_px: 598.5, fy_px: 598.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 47.6349737, lat_deg: 26.5093608, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: 47.6349316, lat_deg: 26.5093675, height_m: 6.9}
- {type: lidar, name: lidar_3, lon_deg: 47.6351276, lat_deg: 26.5086647, height_m: 7.3}
- {type: lidar, name: lidar_4, lon_deg: 47.6384815, lat_deg: 26.511713, height_m: 5.0}
- {type: lidar, name: lidar_5, lon_deg: 47.63885, lat_deg: 26.5120946, height_m: 4.4}
- {type: lidar, name: lidar_6, lon_deg: 47.6383073, lat_deg: 26.5124693, height_m: 7.6}
- {type: lidar, name: lidar_7, lon_deg: 47.6380134, lat_deg: 26.5139741, height_m: 7.9}
- {type: lidar, name: lidar_8, lon_deg: 47.6382699, lat_deg: 26.5139765, height_m: 8.0}
- {type: lidar, name: lidar_9, lon_deg: 47.6388577, lat_deg: 26.508971, height_m: 7.3}
- {type: lidar, name: lidar_10, lon_deg: 47.6385999, lat_deg: 26.5107359, height_m: 4.3}
- {type: lidar, name: lidar_11, lon_deg: 47.638698, lat_deg: 26.5099823, height_m: 4.9}
- {type: lidar, name: lidar_12, lon_deg: 47.6381486, lat_deg: 26.5133692, height_m: 6.3}
- {type: lidar, name: lidar_13, lon_deg: 47.6390498, lat_deg: 26.5075982, height_m: 6.8}
- {type: lidar, name: lidar_14, lon_deg: 47.6388321, lat_deg: 26.508957, height_m: 4.5}
