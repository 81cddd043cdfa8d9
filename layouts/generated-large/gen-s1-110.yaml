# Generated site 110 (seed 1): open harbour, coast facing 276 deg, 19 camera(s) and 11 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-110
description: 'Generated site 110 (seed 1): open harbour, coast facing 276 deg, 19 camera(s) and 11 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -62.7048125, lat_deg: 29.610453}
land_file: gen-s1-110_land.geojson
domain: {lon_min_deg: -62.7157567, lat_min_deg: 29.6041051, lon_max_deg: -62.693867, lat_max_deg: 29.6168}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 209.2
    points:
    - [-62.7015685, 29.6128747]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -62.7009329, lat_deg: 29.612406, height_m: 20.0, yaw_deg: 260.8, pitch_deg: 6.6,
  fx_px: 515.1, fy_px: 515.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -62.70118, lat_deg: 29.6118837, height_m: 21.9, yaw_deg: 264.8, pitch_deg: 6.9,
  fx_px: 591.4, fy_px: 591.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -62.7008562, lat_deg: 29.6128123, height_m: 21.9, yaw_deg: 252.0, pitch_deg: 7.4,
  fx_px: 528.2, fy_px: 528.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -62.7014505, lat_deg: 29.6093966, height_m: 10.8, yaw_deg: 294.6, pitch_deg: 5.1,
  fx_px: 558.2, fy_px: 558.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -62.7015185, lat_deg: 29.6091583, height_m: 13.4, yaw_deg: 302.5, pitch_deg: 4.2,
  fx_px: 654.7, fy_px: 654.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -62.7013953, lat_deg: 29.6093105, height_m: 11.8, yaw_deg: 295.7, pitch_deg: 4.8,
  fx_px: 505.0, fy_px: 505.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -62.7012047, lat_deg: 29.6096518, height_m: 11.7, yaw_deg: 293.4, pitch_deg: 5.4,
  fx_px: 550.1, fy_px: 550.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -62.7010533, lat_deg: 29.6080989, height_m: 14.5, yaw_deg: 246.0, pitch_deg: 4.2,
  fx_px: 596.2, fy_px: 596.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -62.7006305, lat_deg: 29.6082048, height_m: 14.4, yaw_deg: 252.9, pitch_deg: 3.8,
  fx_px: 701.6, fy_px: 701.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -62.701013, lat_deg: 29.6079573, height_m: 16.6, yaw_deg: 252.2, pitch_deg: 3.9,
  fx_px: 558.0, fy_px: 558.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -62.7011384, lat_deg: 29.6065812, height_m: 11.6, yaw_deg: 265.0, pitch_deg: 2.6,
  fx_px: 1192.4, fy_px: 1192.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -62.7011929, lat_deg: 29.6054125, height_m: 12.2, yaw_deg: 286.7, pitch_deg: 5.9,
  fx_px: 671.7, fy_px: 671.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -62.7011311, lat_deg: 29.6075611, height_m: 25.1, yaw_deg: 304.7, pitch_deg: 2.0,
  fx_px: 499.7, fy_px: 499.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -62.701478, lat_deg: 29.6116761, height_m: 27.4, yaw_deg: 260.2, pitch_deg: 2.8,
  fx_px: 1243.2, fy_px: 1243.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -62.7010838, lat_deg: 29.6060423, height_m: 10.4, yaw_deg: 244.5, pitch_deg: 3.7,
  fx_px: 551.2, fy_px: 551.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -62.7009663, lat_deg: 29.6123527, height_m: 27.8, yaw_deg: 249.0, pitch_deg: 1.3,
  fx_px: 1600.0, fy_px: 1600.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -62.7015665, lat_deg: 29.6110392, height_m: 32.8, yaw_deg: 290.4, pitch_deg: 4.3,
  fx_px: 634.8, fy_px: 634.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -62.7011058, lat_deg: 29.6057405, height_m: 18.4, yaw_deg: 300.2, pitch_deg: 7.6,
  fx_px: 1145.6, fy_px: 1145.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -62.7016672, lat_deg: 29.6109694, height_m: 16.7, yaw_deg: 275.8, pitch_deg: 2.2,
  fx_px: 1610.6, fy_px: 1610.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -62.702146, lat_deg: 29.6129266, height_m: 6.6}
- {type: lidar, name: lidar_2, lon_deg: -62.7009209, lat_deg: 29.6122723, height_m: 5.9}
- {type: lidar, name: lidar_3, lon_deg: -62.700384, lat_deg: 29.6143124, height_m: 7.3}
- {type: lidar, name: lidar_4, lon_deg: -62.7001273, lat_deg: 29.6159518, height_m: 7.9}
- {type: lidar, name: lidar_5, lon_deg: -62.6999968, lat_deg: 29.6157588, height_m: 8.0}
- {type: lidar, name: lidar_6, lon_deg: -62.6997828, lat_deg: 29.616115, height_m: 7.5}
- {type: lidar, name: lidar_7, lon_deg: -62.7001332, lat_deg: 29.6159037, height_m: 7.8}
- {type: lidar, name: lidar_8, lon_deg: -62.7016674, lat_deg: 29.6112365, height_m: 7.6}
- {type: lidar, name: lidar_9, lon_deg: -62.7012611, lat_deg: 29.6113123, height_m: 7.6}
- {type: lidar, name: lidar_10, lon_deg: -62.7017521, lat_deg: 29.610819, height_m: 4.2}
- {type: lidar, name: lidar_11, lon_deg: -62.7002787, lat_deg: 29.6152179, height_m: 4.0}
