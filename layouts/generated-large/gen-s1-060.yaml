# Generated site 60 (seed 1): basin harbour, coast facing 212 deg, 13 camera(s) and 9 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-060
description: 'Generated site 60 (seed 1): basin harbour, coast facing 212 deg, 13 camera(s) and 9 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 83.2349877, lat_deg: -32.9940455}
land_file: gen-s1-060_land.geojson
domain: {lon_min_deg: 83.2221416, lat_min_deg: -33.0027147, lon_max_deg: 83.2478312, lat_max_deg: -32.9853749}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 279.4
    points:
    - [83.2331886, -32.9917395]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 83.2343375, lat_deg: -32.9906394, height_m: 13.2, yaw_deg: 225.1, pitch_deg: 5.3,
  fx_px: 502.6, fy_px: 502.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 83.2342422, lat_deg: -32.9904506, height_m: 10.4, yaw_deg: 216.4, pitch_deg: 4.6,
  fx_px: 502.4, fy_px: 502.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 83.2343091, lat_deg: -32.9907813, height_m: 11.8, yaw_deg: 237.3, pitch_deg: 6.1,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 83.2318319, lat_deg: -32.9891432, height_m: 13.5, yaw_deg: 244.4, pitch_deg: 6.5,
  fx_px: 640.9, fy_px: 640.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 83.2320378, lat_deg: -32.9891939, height_m: 11.5, yaw_deg: 230.8, pitch_deg: 6.1,
  fx_px: 654.4, fy_px: 654.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 83.2296308, lat_deg: -32.9880498, height_m: 19.0, yaw_deg: 184.4, pitch_deg: 6.1,
  fx_px: 457.7, fy_px: 457.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 83.233885, lat_deg: -32.9906662, height_m: 18.2, yaw_deg: 199.4, pitch_deg: 1.2,
  fx_px: 588.3, fy_px: 588.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 83.2370009, lat_deg: -32.9917615, height_m: 13.6, yaw_deg: 226.3, pitch_deg: 2.8,
  fx_px: 651.1, fy_px: 651.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 83.2441457, lat_deg: -32.9952574, height_m: 14.3, yaw_deg: 209.5, pitch_deg: 1.1,
  fx_px: 1297.0, fy_px: 1297.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 83.2291533, lat_deg: -32.9878231, height_m: 19.4, yaw_deg: 207.0, pitch_deg: 1.7,
  fx_px: 1661.4, fy_px: 1661.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 83.2361859, lat_deg: -32.9915401, height_m: 20.2, yaw_deg: 220.2, pitch_deg: 4.1,
  fx_px: 1266.1, fy_px: 1266.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 83.2432089, lat_deg: -32.9950711, height_m: 22.7, yaw_deg: 227.3, pitch_deg: 5.0,
  fx_px: 525.6, fy_px: 525.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 83.2400745, lat_deg: -32.9937493, height_m: 14.2, yaw_deg: 183.4, pitch_deg: 2.2,
  fx_px: 728.7, fy_px: 728.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 83.2338761, lat_deg: -32.9938462, height_m: 7.6}
- {type: lidar, name: lidar_2, lon_deg: 83.2332469, lat_deg: -32.9935612, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: 83.2341019, lat_deg: -32.9907146, height_m: 4.1}
- {type: lidar, name: lidar_4, lon_deg: 83.2340789, lat_deg: -32.9907254, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: 83.23365, lat_deg: -32.9905797, height_m: 7.1}
- {type: lidar, name: lidar_6, lon_deg: 83.2355539, lat_deg: -32.9913347, height_m: 4.6}
- {type: lidar, name: lidar_7, lon_deg: 83.2358756, lat_deg: -32.9914827, height_m: 4.9}
- {type: lidar, name: lidar_8, lon_deg: 83.2356348, lat_deg: -32.9913976, height_m: 4.3}
- {type: lidar, name: lidar_9, lon_deg: 83.2316331, lat_deg: -32.9891701, height_m: 5.6}
