# Generated site 19 (seed 1): basin harbour, coast facing 158 deg, 15 camera(s) and 7 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-019
description: 'Generated site 19 (seed 1): basin harbour, coast facing 158 deg, 15 camera(s) and 7 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 121.5052144, lat_deg: 28.231953}
land_file: gen-s1-019_land.geojson
domain: {lon_min_deg: 121.4959976, lat_min_deg: 28.2236859, lon_max_deg: 121.5144326, lat_max_deg: 28.2402196}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 306.6
    points:
    - [121.507752, 28.2349884]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 121.5067075, lat_deg: 28.2361666, height_m: 9.5, yaw_deg: 124.3, pitch_deg: 7.5,
  fx_px: 711.8, fy_px: 711.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 121.506756, lat_deg: 28.2363243, height_m: 8.0, yaw_deg: 132.9, pitch_deg: 7.9,
  fx_px: 610.4, fy_px: 610.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 121.5080358, lat_deg: 28.2370078, height_m: 20.5, yaw_deg: 151.7, pitch_deg: 7.2,
  fx_px: 583.6, fy_px: 583.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 121.507369, lat_deg: 28.2367069, height_m: 19.6, yaw_deg: 137.0, pitch_deg: 6.6,
  fx_px: 518.8, fy_px: 518.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 121.50967, lat_deg: 28.2378322, height_m: 19.5, yaw_deg: 130.4, pitch_deg: 2.0,
  fx_px: 2158.1, fy_px: 2158.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 121.5096974, lat_deg: 28.237784, height_m: 20.3, yaw_deg: 141.1, pitch_deg: 2.4,
  fx_px: 1859.6, fy_px: 1859.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 121.4973471, lat_deg: 28.2329948, height_m: 28.3, yaw_deg: 159.2, pitch_deg: 4.8,
  fx_px: 478.6, fy_px: 478.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 121.4974053, lat_deg: 28.2329397, height_m: 31.3, yaw_deg: 151.4, pitch_deg: 4.3,
  fx_px: 542.8, fy_px: 542.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 121.4998558, lat_deg: 28.2343013, height_m: 19.5, yaw_deg: 166.1, pitch_deg: 6.1,
  fx_px: 571.0, fy_px: 571.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 121.5000918, lat_deg: 28.2346057, height_m: 22.6, yaw_deg: 135.3, pitch_deg: 5.1,
  fx_px: 1194.0, fy_px: 1194.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 121.5058598, lat_deg: 28.2359979, height_m: 11.6, yaw_deg: 136.9, pitch_deg: 4.9,
  fx_px: 1296.3, fy_px: 1296.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 121.4968444, lat_deg: 28.232806, height_m: 29.0, yaw_deg: 176.7, pitch_deg: 2.5,
  fx_px: 750.4, fy_px: 750.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 121.5022294, lat_deg: 28.2351858, height_m: 23.8, yaw_deg: 171.2, pitch_deg: 2.4,
  fx_px: 1906.1, fy_px: 1906.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 121.5100681, lat_deg: 28.2380346, height_m: 11.7, yaw_deg: 147.8, pitch_deg: 7.7,
  fx_px: 532.5, fy_px: 532.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 121.5053007, lat_deg: 28.2358764, height_m: 23.3, yaw_deg: 140.2, pitch_deg: 3.2,
  fx_px: 1528.1, fy_px: 1528.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 121.5102751, lat_deg: 28.2339862, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 121.509678, lat_deg: 28.2337322, height_m: 7.3}
- {type: lidar, name: lidar_3, lon_deg: 121.5049993, lat_deg: 28.2357142, height_m: 7.5}
- {type: lidar, name: lidar_4, lon_deg: 121.5075849, lat_deg: 28.236671, height_m: 7.1}
- {type: lidar, name: lidar_5, lon_deg: 121.5072131, lat_deg: 28.2366306, height_m: 7.8}
- {type: lidar, name: lidar_6, lon_deg: 121.5077678, lat_deg: 28.2369505, height_m: 6.8}
- {type: lidar, name: lidar_7, lon_deg: 121.5075543, lat_deg: 28.2366105, height_m: 7.6}
