# Generated site 21 (seed 1): estuary harbour, coast facing 64 deg, 22 camera(s) and 12 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-021
description: 'Generated site 21 (seed 1): estuary harbour, coast facing 64 deg, 22 camera(s) and 12 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -22.544291, lat_deg: 44.5950121}
land_file: gen-s1-021_land.geojson
domain: {lon_min_deg: -22.5577539, lat_min_deg: 44.5873595, lon_max_deg: -22.5308245, lat_max_deg: 44.6026632}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 182.8
    points:
    - [-22.545859, 44.594599]
    - [-22.5978424, 44.5761565]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -22.5460004, lat_deg: 44.5886926, height_m: 26.6, yaw_deg: 84.6, pitch_deg: 3.6,
  fx_px: 1420.7, fy_px: 1420.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -22.5460372, lat_deg: 44.5887722, height_m: 23.7, yaw_deg: 95.5, pitch_deg: 3.2,
  fx_px: 1478.2, fy_px: 1478.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -22.5459983, lat_deg: 44.5887676, height_m: 27.6, yaw_deg: 81.2, pitch_deg: 2.8,
  fx_px: 1540.2, fy_px: 1540.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -22.5458794, lat_deg: 44.5885802, height_m: 29.3, yaw_deg: 57.5, pitch_deg: 1.4,
  fx_px: 574.5, fy_px: 574.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -22.5461572, lat_deg: 44.588458, height_m: 29.7, yaw_deg: 62.3, pitch_deg: 2.3,
  fx_px: 610.6, fy_px: 610.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -22.5458553, lat_deg: 44.5884228, height_m: 30.8, yaw_deg: 55.5, pitch_deg: 1.7,
  fx_px: 483.6, fy_px: 483.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -22.5465064, lat_deg: 44.5893139, height_m: 13.2, yaw_deg: 58.7, pitch_deg: 4.0,
  fx_px: 2566.8, fy_px: 2566.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -22.5470674, lat_deg: 44.5896, height_m: 15.3, yaw_deg: 72.6, pitch_deg: 4.8,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -22.5463474, lat_deg: 44.5891175, height_m: 15.7, yaw_deg: 55.0, pitch_deg: 3.3,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -22.5471049, lat_deg: 44.5891078, height_m: 12.2, yaw_deg: 42.4, pitch_deg: 4.5,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -22.5452451, lat_deg: 44.5881957, height_m: 27.0, yaw_deg: 36.3, pitch_deg: 1.1,
  fx_px: 1986.7, fy_px: 1986.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -22.5463239, lat_deg: 44.5888547, height_m: 32.2, yaw_deg: 96.7, pitch_deg: 1.8,
  fx_px: 500.6, fy_px: 500.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -22.5485985, lat_deg: 44.5920971, height_m: 17.6, yaw_deg: 60.6, pitch_deg: 1.6,
  fx_px: 1255.1, fy_px: 1255.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -22.5473181, lat_deg: 44.5906163, height_m: 24.7, yaw_deg: 59.9, pitch_deg: 5.2,
  fx_px: 502.8, fy_px: 502.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -22.5464347, lat_deg: 44.5892513, height_m: 28.4, yaw_deg: 73.3, pitch_deg: 7.6,
  fx_px: 2586.5, fy_px: 2586.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -22.5526081, lat_deg: 44.5987883, height_m: 21.7, yaw_deg: 95.2, pitch_deg: 4.4,
  fx_px: 574.3, fy_px: 574.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -22.5512525, lat_deg: 44.5972331, height_m: 15.2, yaw_deg: 47.9, pitch_deg: 6.1,
  fx_px: 1430.9, fy_px: 1430.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -22.5447617, lat_deg: 44.58779, height_m: 20.2, yaw_deg: 41.0, pitch_deg: 6.5,
  fx_px: 1336.7, fy_px: 1336.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -22.5481695, lat_deg: 44.5917568, height_m: 33.8, yaw_deg: 67.3, pitch_deg: 5.2,
  fx_px: 1963.8, fy_px: 1963.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -22.5485486, lat_deg: 44.5920303, height_m: 31.0, yaw_deg: 71.8, pitch_deg: 6.5,
  fx_px: 501.6, fy_px: 501.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -22.547108, lat_deg: 44.5898828, height_m: 22.3, yaw_deg: 47.7, pitch_deg: 7.1,
  fx_px: 698.4, fy_px: 698.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -22.5526169, lat_deg: 44.5987201, height_m: 19.4, yaw_deg: 88.6, pitch_deg: 3.9,
  fx_px: 727.9, fy_px: 727.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -22.5467275, lat_deg: 44.5953843, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -22.5506432, lat_deg: 44.5917199, height_m: 6.2}
- {type: lidar, name: lidar_3, lon_deg: -22.5455095, lat_deg: 44.5936298, height_m: 5.2}
- {type: lidar, name: lidar_4, lon_deg: -22.5474276, lat_deg: 44.5908531, height_m: 7.5}
- {type: lidar, name: lidar_5, lon_deg: -22.5478479, lat_deg: 44.5913023, height_m: 8.0}
- {type: lidar, name: lidar_6, lon_deg: -22.548184, lat_deg: 44.5907241, height_m: 6.6}
- {type: lidar, name: lidar_7, lon_deg: -22.5476685, lat_deg: 44.5902844, height_m: 6.5}
- {type: lidar, name: lidar_8, lon_deg: -22.5473564, lat_deg: 44.5907766, height_m: 6.4}
- {type: lidar, name: lidar_9, lon_deg: -22.5478316, lat_deg: 44.5906819, height_m: 6.1}
- {type: lidar, name: lidar_10, lon_deg: -22.5505093, lat_deg: 44.5965667, height_m: 4.3}
- {type: lidar, name: lidar_11, lon_deg: -22.5500935, lat_deg: 44.5955864, height_m: 7.8}
- {type: lidar, name: lidar_12, lon_deg: -22.5501344, lat_deg: 44.5958221, height_m: 4.2}
