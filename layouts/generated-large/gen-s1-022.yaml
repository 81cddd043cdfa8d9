# Generated site 22 (seed 1): basin harbour, coast facing 143 deg, 10 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-022
description: 'Generated site 22 (seed 1): basin harbour, coast facing 143 deg, 10 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 144.2528739, lat_deg: -27.4657995}
land_file: gen-s1-022_land.geojson
domain: {lon_min_deg: 144.241291, lat_min_deg: -27.4726194, lon_max_deg: 144.2644553, lat_max_deg: -27.4589786}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 257.2
    points:
    - [144.2514031, -27.4653826]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 144.2463692, lat_deg: -27.4666098, height_m: 32.4, yaw_deg: 170.2, pitch_deg: 3.1,
  fx_px: 1232.9, fy_px: 1232.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 144.2463263, lat_deg: -27.4665566, height_m: 33.7, yaw_deg: 165.0, pitch_deg: 3.8,
  fx_px: 1392.5, fy_px: 1392.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 144.2502671, lat_deg: -27.4645559, height_m: 18.7, yaw_deg: 134.1, pitch_deg: 1.2,
  fx_px: 569.6, fy_px: 569.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 144.250297, lat_deg: -27.4645921, height_m: 18.4, yaw_deg: 152.1, pitch_deg: 1.8,
  fx_px: 670.3, fy_px: 670.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 144.2541777, lat_deg: -27.4613349, height_m: 10.5, yaw_deg: 112.0, pitch_deg: 6.0,
  fx_px: 2303.3, fy_px: 2303.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 144.2489294, lat_deg: -27.4653379, height_m: 28.2, yaw_deg: 174.4, pitch_deg: 3.0,
  fx_px: 1568.9, fy_px: 1568.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 144.2517064, lat_deg: -27.4633041, height_m: 12.2, yaw_deg: 164.8, pitch_deg: 5.8,
  fx_px: 2299.6, fy_px: 2299.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 144.2454787, lat_deg: -27.46707, height_m: 29.9, yaw_deg: 137.8, pitch_deg: 7.6,
  fx_px: 2503.3, fy_px: 2503.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 144.2515034, lat_deg: -27.4634354, height_m: 15.4, yaw_deg: 124.9, pitch_deg: 7.0,
  fx_px: 756.2, fy_px: 756.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 144.2542788, lat_deg: -27.4613236, height_m: 20.3, yaw_deg: 164.6, pitch_deg: 4.3,
  fx_px: 496.6, fy_px: 496.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 144.253612, lat_deg: -27.4657875, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 144.2531276, lat_deg: -27.4661628, height_m: 4.3}
- {type: lidar, name: lidar_3, lon_deg: 144.253468, lat_deg: -27.465748, height_m: 4.5}
- {type: lidar, name: lidar_4, lon_deg: 144.2479801, lat_deg: -27.465863, height_m: 4.4}
- {type: lidar, name: lidar_5, lon_deg: 144.2507352, lat_deg: -27.4642655, height_m: 7.9}
