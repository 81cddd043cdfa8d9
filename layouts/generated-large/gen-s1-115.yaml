# Generated site 115 (seed 1): estuary harbour, coast facing 250 deg, 18 camera(s) and 8 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-115
description: 'Generated site 115 (seed 1): estuary harbour, coast facing 250 deg, 18 camera(s) and 8 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -88.3331568, lat_deg: -22.0057496}
land_file: gen-s1-115_land.geojson
domain: {lon_min_deg: -88.3421174, lat_min_deg: -22.01474, lon_max_deg: -88.3241974, lat_max_deg: -21.9967586}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 186.6
    points:
    - [-88.330715, -22.0056202]
    - [-88.2927835, -21.9928004]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -88.3305073, lat_deg: -21.9998491, height_m: 9.7, yaw_deg: 227.4, pitch_deg: 1.4,
  fx_px: 460.5, fy_px: 460.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -88.3303436, lat_deg: -21.9999012, height_m: 11.0, yaw_deg: 226.7, pitch_deg: 2.4,
  fx_px: 499.0, fy_px: 499.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -88.3271327, lat_deg: -22.0089021, height_m: 10.7, yaw_deg: 229.2, pitch_deg: 4.2,
  fx_px: 1458.2, fy_px: 1458.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -88.3269567, lat_deg: -22.0087762, height_m: 11.9, yaw_deg: 240.4, pitch_deg: 4.0,
  fx_px: 1423.6, fy_px: 1423.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -88.3300809, lat_deg: -22.0027374, height_m: 17.3, yaw_deg: 275.0, pitch_deg: 7.2,
  fx_px: 531.9, fy_px: 531.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -88.3296018, lat_deg: -22.0030322, height_m: 18.2, yaw_deg: 275.0, pitch_deg: 7.1,
  fx_px: 607.9, fy_px: 607.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -88.3300446, lat_deg: -22.002703, height_m: 20.0, yaw_deg: 278.4, pitch_deg: 6.3,
  fx_px: 457.2, fy_px: 457.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -88.3301362, lat_deg: -22.0024761, height_m: 18.4, yaw_deg: 260.5, pitch_deg: 6.7,
  fx_px: 588.9, fy_px: 588.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -88.3280941, lat_deg: -22.0074785, height_m: 27.3, yaw_deg: 233.0, pitch_deg: 2.2,
  fx_px: 674.5, fy_px: 674.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -88.3299322, lat_deg: -22.0033145, height_m: 28.4, yaw_deg: 267.9, pitch_deg: 6.4,
  fx_px: 479.5, fy_px: 479.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -88.3283268, lat_deg: -22.0066985, height_m: 28.1, yaw_deg: 236.7, pitch_deg: 3.7,
  fx_px: 733.8, fy_px: 733.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -88.3310355, lat_deg: -21.9988343, height_m: 32.4, yaw_deg: 279.8, pitch_deg: 2.1,
  fx_px: 739.8, fy_px: 739.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -88.3284341, lat_deg: -22.0063696, height_m: 15.0, yaw_deg: 233.1, pitch_deg: 5.6,
  fx_px: 1231.9, fy_px: 1231.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -88.3282475, lat_deg: -22.0073097, height_m: 33.4, yaw_deg: 248.4, pitch_deg: 4.6,
  fx_px: 468.7, fy_px: 468.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -88.330596, lat_deg: -22.0009052, height_m: 14.9, yaw_deg: 259.4, pitch_deg: 2.6,
  fx_px: 525.6, fy_px: 525.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -88.3300398, lat_deg: -22.0030603, height_m: 13.0, yaw_deg: 270.3, pitch_deg: 6.6,
  fx_px: 715.8, fy_px: 715.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -88.3306933, lat_deg: -21.9991346, height_m: 22.4, yaw_deg: 226.1, pitch_deg: 5.1,
  fx_px: 1511.6, fy_px: 1511.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -88.3282851, lat_deg: -22.0068271, height_m: 11.5, yaw_deg: 247.4, pitch_deg: 4.5,
  fx_px: 717.9, fy_px: 717.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -88.3280745, lat_deg: -22.0035605, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -88.3283117, lat_deg: -22.0036934, height_m: 5.9}
- {type: lidar, name: lidar_3, lon_deg: -88.3301362, lat_deg: -22.0065004, height_m: 6.0}
- {type: lidar, name: lidar_4, lon_deg: -88.330875, lat_deg: -22.0045985, height_m: 7.3}
- {type: lidar, name: lidar_5, lon_deg: -88.3303809, lat_deg: -22.0044545, height_m: 8.0}
- {type: lidar, name: lidar_6, lon_deg: -88.3284211, lat_deg: -22.0069567, height_m: 6.1}
- {type: lidar, name: lidar_7, lon_deg: -88.3302062, lat_deg: -22.0023242, height_m: 4.2}
- {type: lidar, name: lidar_8, lon_deg: -88.330199, lat_deg: -22.0024487, height_m: 5.3}
