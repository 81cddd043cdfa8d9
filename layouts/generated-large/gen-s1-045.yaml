# Generated site 45 (seed 1): basin harbour, coast facing 4 deg, 15 camera(s) and 9 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-045
description: 'Generated site 45 (seed 1): basin harbour, coast facing 4 deg, 15 camera(s) and 9 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -110.3286589, lat_deg: -3.63819}
land_file: gen-s1-045_land.geojson
domain: {lon_min_deg: -110.3396322, lat_min_deg: -3.6448409, lon_max_deg: -110.3176858, lat_max_deg: -3.631539}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 319.0
    points:
    - [-110.3270439, -3.6385918]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -110.3252527, lat_deg: -3.6404274, height_m: 14.6, yaw_deg: 359.4, pitch_deg: 5.1,
  fx_px: 2319.5, fy_px: 2319.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -110.3250456, lat_deg: -3.6405651, height_m: 14.2, yaw_deg: 5.7, pitch_deg: 4.2,
  fx_px: 2135.7, fy_px: 2135.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -110.3254992, lat_deg: -3.6408771, height_m: 16.5, yaw_deg: 348.8, pitch_deg: 5.1,
  fx_px: 2081.9, fy_px: 2081.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -110.3297559, lat_deg: -3.6400146, height_m: 25.8, yaw_deg: 27.8, pitch_deg: 2.5,
  fx_px: 1670.6, fy_px: 1670.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -110.3300025, lat_deg: -3.6405715, height_m: 27.5, yaw_deg: 32.7, pitch_deg: 3.1,
  fx_px: 1599.0, fy_px: 1599.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -110.3298822, lat_deg: -3.6400169, height_m: 26.0, yaw_deg: 19.4, pitch_deg: 3.0,
  fx_px: 1937.5, fy_px: 1937.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -110.3282328, lat_deg: -3.6400781, height_m: 16.7, yaw_deg: 12.4, pitch_deg: 7.6,
  fx_px: 1465.6, fy_px: 1465.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -110.3282654, lat_deg: -3.6400358, height_m: 14.4, yaw_deg: 358.3, pitch_deg: 6.7,
  fx_px: 1728.2, fy_px: 1728.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -110.3319666, lat_deg: -3.6401531, height_m: 34.7, yaw_deg: 354.8, pitch_deg: 3.5,
  fx_px: 1200.8, fy_px: 1200.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -110.3277069, lat_deg: -3.6400709, height_m: 12.0, yaw_deg: 38.8, pitch_deg: 2.1,
  fx_px: 1583.0, fy_px: 1583.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -110.3244931, lat_deg: -3.6403213, height_m: 24.8, yaw_deg: 22.6, pitch_deg: 3.6,
  fx_px: 743.2, fy_px: 743.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -110.3266945, lat_deg: -3.6401616, height_m: 31.0, yaw_deg: 337.9, pitch_deg: 5.7,
  fx_px: 1274.2, fy_px: 1274.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -110.3284574, lat_deg: -3.640109, height_m: 19.9, yaw_deg: 358.8, pitch_deg: 5.5,
  fx_px: 475.1, fy_px: 475.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -110.3287982, lat_deg: -3.6402382, height_m: 21.7, yaw_deg: 23.0, pitch_deg: 4.0,
  fx_px: 2195.4, fy_px: 2195.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -110.3249068, lat_deg: -3.6403748, height_m: 17.2, yaw_deg: 20.9, pitch_deg: 3.6,
  fx_px: 2376.6, fy_px: 2376.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -110.3286599, lat_deg: -3.6366021, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -110.3286356, lat_deg: -3.6365599, height_m: 6.7}
- {type: lidar, name: lidar_3, lon_deg: -110.3286641, lat_deg: -3.6365875, height_m: 7.3}
- {type: lidar, name: lidar_4, lon_deg: -110.3282797, lat_deg: -3.6365936, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: -110.3250813, lat_deg: -3.6402987, height_m: 5.1}
- {type: lidar, name: lidar_6, lon_deg: -110.3291508, lat_deg: -3.6400105, height_m: 4.6}
- {type: lidar, name: lidar_7, lon_deg: -110.3289338, lat_deg: -3.6400527, height_m: 7.9}
- {type: lidar, name: lidar_8, lon_deg: -110.324113, lat_deg: -3.6404157, height_m: 4.7}
- {type: lidar, name: lidar_9, lon_deg: -110.3291971, lat_deg: -3.6400225, height_m: 5.5}
