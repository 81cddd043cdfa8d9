# Generated site 5 (seed 1): open harbour, coast facing 19 deg, 13 camera(s) and 5 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-005
description: 'Generated site 5 (seed 1): open harbour, coast facing 19 deg, 13 camera(s) and 5 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 150.4806902, lat_deg: 44.337349}
land_file: gen-s1-005_land.geojson
domain: {lon_min_deg: 150.4674701, lat_min_deg: 44.3289951, lon_max_deg: 150.4939141, lat_max_deg: 44.3457013}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 226.1
    points:
    - [150.4766526, 44.3358148]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 150.4850154, lat_deg: 44.3331128, height_m: 26.3, yaw_deg: 9.7, pitch_deg: 7.1,
  fx_px: 1431.5, fy_px: 1431.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 150.4848005, lat_deg: 44.3330065, height_m: 27.2, yaw_deg: 24.9, pitch_deg: 7.1,
  fx_px: 1710.5, fy_px: 1710.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 150.4749683, lat_deg: 44.3354683, height_m: 19.0, yaw_deg: 38.1, pitch_deg: 7.4,
  fx_px: 496.8, fy_px: 496.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 150.4750786, lat_deg: 44.3354105, height_m: 21.1, yaw_deg: 27.3, pitch_deg: 6.8,
  fx_px: 497.6, fy_px: 497.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 150.4730366, lat_deg: 44.3365651, height_m: 32.8, yaw_deg: 30.2, pitch_deg: 5.4,
  fx_px: 2293.7, fy_px: 2293.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 150.4730552, lat_deg: 44.3362974, height_m: 31.7, yaw_deg: 41.8, pitch_deg: 5.9,
  fx_px: 2083.3, fy_px: 2083.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 150.4777437, lat_deg: 44.3341861, height_m: 22.4, yaw_deg: 19.0, pitch_deg: 4.3,
  fx_px: 2396.9, fy_px: 2396.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 150.4787374, lat_deg: 44.3339429, height_m: 25.0, yaw_deg: 355.5, pitch_deg: 5.7,
  fx_px: 2308.8, fy_px: 2308.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 150.4794967, lat_deg: 44.3339486, height_m: 24.5, yaw_deg: 35.9, pitch_deg: 6.6,
  fx_px: 1859.1, fy_px: 1859.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 150.4841926, lat_deg: 44.3334057, height_m: 16.3, yaw_deg: 20.5, pitch_deg: 6.0,
  fx_px: 1426.1, fy_px: 1426.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 150.4866667, lat_deg: 44.3329112, height_m: 33.6, yaw_deg: 51.1, pitch_deg: 1.1,
  fx_px: 2564.0, fy_px: 2564.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 150.4740128, lat_deg: 44.3358761, height_m: 30.5, yaw_deg: 358.7, pitch_deg: 5.1,
  fx_px: 1441.0, fy_px: 1441.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 150.4751899, lat_deg: 44.3353551, height_m: 19.2, yaw_deg: 49.5, pitch_deg: 6.7,
  fx_px: 1161.8, fy_px: 1161.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 150.4769506, lat_deg: 44.3364368, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 150.4767933, lat_deg: 44.3362117, height_m: 7.1}
- {type: lidar, name: lidar_3, lon_deg: 150.4755902, lat_deg: 44.3352577, height_m: 5.4}
- {type: lidar, name: lidar_4, lon_deg: 150.4774904, lat_deg: 44.3344564, height_m: 7.7}
- {type: lidar, name: lidar_5, lon_deg: 150.4794523, lat_deg: 44.3340668, height_m: 6.9}
