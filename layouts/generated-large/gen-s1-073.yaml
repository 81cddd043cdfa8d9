# Generated site 73 (seed 1): basin harbour, coast facing 91 deg, 13 camera(s) and 9 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-073
description: 'Generated site 73 (seed 1): basin harbour, coast facing 91 deg, 13 camera(s) and 9 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -11.0342895, lat_deg: -54.8717168}
land_file: gen-s1-073_land.geojson
domain: {lon_min_deg: -11.0517637, lat_min_deg: -54.881069, lon_max_deg: -11.0168234, lat_max_deg: -54.8623621}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 303.6
    points:
    - [-11.0355351, -54.874673]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -11.0378955, lat_deg: -54.8729068, height_m: 21.7, yaw_deg: 69.2, pitch_deg: 7.5,
  fx_px: 632.5, fy_px: 632.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -11.037692, lat_deg: -54.8729024, height_m: 23.5, yaw_deg: 70.1, pitch_deg: 6.5,
  fx_px: 686.5, fy_px: 686.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -11.0377378, lat_deg: -54.872744, height_m: 21.9, yaw_deg: 81.4, pitch_deg: 7.4,
  fx_px: 1890.8, fy_px: 1890.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -11.0377654, lat_deg: -54.8729329, height_m: 24.6, yaw_deg: 64.0, pitch_deg: 6.4,
  fx_px: 1571.1, fy_px: 1571.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -11.0377763, lat_deg: -54.8728355, height_m: 24.8, yaw_deg: 63.2, pitch_deg: 8.0,
  fx_px: 2114.4, fy_px: 2114.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -11.0374556, lat_deg: -54.8726867, height_m: 24.7, yaw_deg: 102.7, pitch_deg: 8.0,
  fx_px: 2325.7, fy_px: 2325.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -11.0369822, lat_deg: -54.8785022, height_m: 15.3, yaw_deg: 61.3, pitch_deg: 3.9,
  fx_px: 538.1, fy_px: 538.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -11.0375593, lat_deg: -54.8721825, height_m: 17.1, yaw_deg: 122.2, pitch_deg: 2.6,
  fx_px: 497.8, fy_px: 497.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -11.0367452, lat_deg: -54.8678371, height_m: 12.4, yaw_deg: 72.2, pitch_deg: 6.6,
  fx_px: 1406.1, fy_px: 1406.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -11.037363, lat_deg: -54.8748215, height_m: 28.0, yaw_deg: 117.5, pitch_deg: 1.9,
  fx_px: 752.3, fy_px: 752.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -11.0367474, lat_deg: -54.8761728, height_m: 12.5, yaw_deg: 124.2, pitch_deg: 7.9,
  fx_px: 1404.0, fy_px: 1404.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -11.0379457, lat_deg: -54.8736636, height_m: 33.7, yaw_deg: 59.9, pitch_deg: 3.1,
  fx_px: 1152.8, fy_px: 1152.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -11.0367709, lat_deg: -54.8755191, height_m: 23.1, yaw_deg: 120.2, pitch_deg: 4.9,
  fx_px: 1159.1, fy_px: 1159.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -11.0333379, lat_deg: -54.8727062, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -11.0332923, lat_deg: -54.8731358, height_m: 6.4}
- {type: lidar, name: lidar_3, lon_deg: -11.0332724, lat_deg: -54.8731305, height_m: 6.1}
- {type: lidar, name: lidar_4, lon_deg: -11.0332925, lat_deg: -54.8732165, height_m: 6.7}
- {type: lidar, name: lidar_5, lon_deg: -11.0332237, lat_deg: -54.873289, height_m: 6.0}
- {type: lidar, name: lidar_6, lon_deg: -11.0375618, lat_deg: -54.8718188, height_m: 7.7}
- {type: lidar, name: lidar_7, lon_deg: -11.0371758, lat_deg: -54.8780073, height_m: 4.8}
- {type: lidar, name: lidar_8, lon_deg: -11.0367001, lat_deg: -54.8770711, height_m: 5.8}
- {type: lidar, name: lidar_9, lon_deg: -11.0372045, lat_deg: -54.8781145, height_m: 7.6}
