# Generated site 112 (seed 1): estuary harbour, coast facing 20 deg, 14 camera(s) and 7 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-112
description: 'Generated site 112 (seed 1): estuary harbour, coast facing 20 deg, 14 camera(s) and 7 LiDAR(s) (4
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -41.7714336, lat_deg: -46.7424996}
land_file: gen-s1-112_land.geojson
domain: {lon_min_deg: -41.7854255, lat_min_deg: -46.7488683, lon_max_deg: -41.7574451, lat_max_deg: -46.7361291}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.2
    points:
    - [-41.7742286, -46.7417499]
    - [-41.7943771, -46.7792859]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -41.7785219, lat_deg: -46.7423514, height_m: 19.8, yaw_deg: 18.3, pitch_deg: 5.0,
  fx_px: 2016.3, fy_px: 2016.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -41.7784032, lat_deg: -46.7423531, height_m: 22.2, yaw_deg: 19.7, pitch_deg: 4.8,
  fx_px: 2115.9, fy_px: 2115.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -41.768849, lat_deg: -46.7450925, height_m: 20.7, yaw_deg: 3.1, pitch_deg: 6.5,
  fx_px: 1619.1, fy_px: 1619.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -41.7688192, lat_deg: -46.7453747, height_m: 18.6, yaw_deg: 5.7, pitch_deg: 6.7,
  fx_px: 1715.3, fy_px: 1715.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -41.7689768, lat_deg: -46.7453185, height_m: 17.9, yaw_deg: 10.0, pitch_deg: 7.1,
  fx_px: 1901.1, fy_px: 1901.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -41.7721144, lat_deg: -46.7440557, height_m: 21.5, yaw_deg: 17.7, pitch_deg: 6.5,
  fx_px: 2044.6, fy_px: 2044.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -41.7724923, lat_deg: -46.7439838, height_m: 21.6, yaw_deg: 27.0, pitch_deg: 7.4,
  fx_px: 1677.5, fy_px: 1677.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -41.7775563, lat_deg: -46.7429262, height_m: 25.4, yaw_deg: 350.3, pitch_deg: 1.1,
  fx_px: 1560.5, fy_px: 1560.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -41.7656725, lat_deg: -46.7456259, height_m: 19.7, yaw_deg: 53.2, pitch_deg: 5.5,
  fx_px: 476.0, fy_px: 476.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -41.7667744, lat_deg: -46.7454246, height_m: 13.6, yaw_deg: 27.3, pitch_deg: 5.8,
  fx_px: 1197.0, fy_px: 1197.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -41.7703734, lat_deg: -46.7445161, height_m: 20.6, yaw_deg: 30.4, pitch_deg: 7.2,
  fx_px: 1668.9, fy_px: 1668.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -41.7698345, lat_deg: -46.7447503, height_m: 19.5, yaw_deg: 8.1, pitch_deg: 6.5,
  fx_px: 2419.5, fy_px: 2419.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -41.7738742, lat_deg: -46.7435279, height_m: 13.0, yaw_deg: 30.7, pitch_deg: 4.1,
  fx_px: 761.9, fy_px: 761.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -41.7775231, lat_deg: -46.7430363, height_m: 9.7, yaw_deg: 27.5, pitch_deg: 4.1,
  fx_px: 652.5, fy_px: 652.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -41.7752947, lat_deg: -46.7417001, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: -41.7733708, lat_deg: -46.7421878, height_m: 4.7}
- {type: lidar, name: lidar_3, lon_deg: -41.7746115, lat_deg: -46.7447308, height_m: 4.3}
- {type: lidar, name: lidar_4, lon_deg: -41.7731915, lat_deg: -46.7435447, height_m: 4.8}
- {type: lidar, name: lidar_5, lon_deg: -41.7701699, lat_deg: -46.7444291, height_m: 4.3}
- {type: lidar, name: lidar_6, lon_deg: -41.769981, lat_deg: -46.7445346, height_m: 4.2}
- {type: lidar, name: lidar_7, lon_deg: -41.770787, lat_deg: -46.7444835, height_m: 4.3}
