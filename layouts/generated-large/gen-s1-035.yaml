# Generated site 35 (seed 1): basin harbour, coast facing 311 deg, 15 camera(s) and 8 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-035
description: 'Generated site 35 (seed 1): basin harbour, coast facing 311 deg, 15 camera(s) and 8 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -119.2233508, lat_deg: 31.7916509}
land_file: gen-s1-035_land.geojson
domain: {lon_min_deg: -119.2355048, lat_min_deg: 31.7827443, lon_max_deg: -119.2111944, lat_max_deg: 31.8005564}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 240.1
    points:
    - [-119.2184035, 31.7926056]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -119.2149702, lat_deg: 31.7946942, height_m: 10.8, yaw_deg: 309.3, pitch_deg: 6.1,
  fx_px: 2366.2, fy_px: 2366.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -119.2149974, lat_deg: 31.7946904, height_m: 11.3, yaw_deg: 291.5, pitch_deg: 6.9,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -119.2149728, lat_deg: 31.7943651, height_m: 13.0, yaw_deg: 331.4, pitch_deg: 6.5,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -119.2151088, lat_deg: 31.7944709, height_m: 9.2, yaw_deg: 292.9, pitch_deg: 6.2,
  fx_px: 2375.9, fy_px: 2375.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -119.2159425, lat_deg: 31.793111, height_m: 22.3, yaw_deg: 337.3, pitch_deg: 5.8,
  fx_px: 502.6, fy_px: 502.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -119.2159629, lat_deg: 31.7932481, height_m: 21.2, yaw_deg: 339.1, pitch_deg: 6.4,
  fx_px: 482.3, fy_px: 482.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -119.2157119, lat_deg: 31.7930874, height_m: 21.0, yaw_deg: 343.7, pitch_deg: 5.0,
  fx_px: 517.8, fy_px: 517.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -119.2163575, lat_deg: 31.7924657, height_m: 8.9, yaw_deg: 289.8, pitch_deg: 7.7,
  fx_px: 1241.4, fy_px: 1241.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -119.2159002, lat_deg: 31.7935985, height_m: 24.7, yaw_deg: 286.3, pitch_deg: 2.9,
  fx_px: 2357.9, fy_px: 2357.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -119.2209291, lat_deg: 31.7882743, height_m: 27.1, yaw_deg: 287.4, pitch_deg: 5.1,
  fx_px: 1448.0, fy_px: 1448.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -119.2155661, lat_deg: 31.794207, height_m: 8.8, yaw_deg: 287.4, pitch_deg: 6.0,
  fx_px: 1989.1, fy_px: 1989.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -119.2259933, lat_deg: 31.7834251, height_m: 26.1, yaw_deg: 341.8, pitch_deg: 6.2,
  fx_px: 1641.6, fy_px: 1641.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -119.2175799, lat_deg: 31.7916989, height_m: 9.7, yaw_deg: 295.7, pitch_deg: 1.1,
  fx_px: 645.5, fy_px: 645.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -119.2213264, lat_deg: 31.7877229, height_m: 15.1, yaw_deg: 325.0, pitch_deg: 1.4,
  fx_px: 1225.1, fy_px: 1225.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -119.2189881, lat_deg: 31.7907136, height_m: 12.3, yaw_deg: 309.1, pitch_deg: 3.7,
  fx_px: 556.6, fy_px: 556.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -119.2199798, lat_deg: 31.7930747, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: -119.219747, lat_deg: 31.7932093, height_m: 6.3}
- {type: lidar, name: lidar_3, lon_deg: -119.2205458, lat_deg: 31.7924614, height_m: 7.5}
- {type: lidar, name: lidar_4, lon_deg: -119.2204982, lat_deg: 31.7924921, height_m: 7.5}
- {type: lidar, name: lidar_5, lon_deg: -119.2200984, lat_deg: 31.789937, height_m: 7.0}
- {type: lidar, name: lidar_6, lon_deg: -119.2152978, lat_deg: 31.7945617, height_m: 6.7}
- {type: lidar, name: lidar_7, lon_deg: -119.2154779, lat_deg: 31.7943659, height_m: 4.8}
- {type: lidar, name: lidar_8, lon_deg: -119.220168, lat_deg: 31.7899124, height_m: 4.4}
