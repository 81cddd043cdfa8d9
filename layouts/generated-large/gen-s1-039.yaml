# Generated site 39 (seed 1): open harbour, coast facing 113 deg, 16 camera(s) and 8 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-039
description: 'Generated site 39 (seed 1): open harbour, coast facing 113 deg, 16 camera(s) and 8 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 84.7456076, lat_deg: -49.2684381}
land_file: gen-s1-039_land.geojson
domain: {lon_min_deg: 84.729275, lat_min_deg: -49.2766414, lon_max_deg: 84.7619348, lat_max_deg: -49.2602325}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 245.1
    points:
    - [84.7433546, -49.2640489]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 84.7395257, lat_deg: -49.2673499, height_m: 26.7, yaw_deg: 94.8, pitch_deg: 2.9,
  fx_px: 633.9, fy_px: 633.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 84.7393913, lat_deg: -49.2676587, height_m: 28.5, yaw_deg: 80.3, pitch_deg: 2.1,
  fx_px: 556.9, fy_px: 556.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 84.738736, lat_deg: -49.267362, height_m: 25.2, yaw_deg: 104.0, pitch_deg: 2.8,
  fx_px: 656.0, fy_px: 656.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 84.7391848, lat_deg: -49.2672174, height_m: 27.2, yaw_deg: 81.4, pitch_deg: 2.9,
  fx_px: 601.8, fy_px: 601.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 84.7390527, lat_deg: -49.267697, height_m: 33.4, yaw_deg: 89.7, pitch_deg: 4.3,
  fx_px: 727.6, fy_px: 727.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 84.7389626, lat_deg: -49.2677728, height_m: 34.3, yaw_deg: 103.8, pitch_deg: 4.2,
  fx_px: 653.9, fy_px: 653.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 84.7348521, lat_deg: -49.2725854, height_m: 12.1, yaw_deg: 119.5, pitch_deg: 5.1,
  fx_px: 460.4, fy_px: 460.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 84.7345368, lat_deg: -49.2725674, height_m: 13.0, yaw_deg: 107.6, pitch_deg: 4.9,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 84.7430703, lat_deg: -49.2607649, height_m: 11.7, yaw_deg: 78.9, pitch_deg: 4.6,
  fx_px: 514.7, fy_px: 514.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 84.7404552, lat_deg: -49.2660595, height_m: 10.0, yaw_deg: 80.4, pitch_deg: 1.1,
  fx_px: 1971.8, fy_px: 1971.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 84.7383268, lat_deg: -49.2686366, height_m: 34.5, yaw_deg: 104.0, pitch_deg: 5.4,
  fx_px: 1909.0, fy_px: 1909.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 84.7356003, lat_deg: -49.2716771, height_m: 12.9, yaw_deg: 95.6, pitch_deg: 2.7,
  fx_px: 1511.3, fy_px: 1511.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 84.7428723, lat_deg: -49.2615343, height_m: 27.0, yaw_deg: 120.3, pitch_deg: 6.3,
  fx_px: 1726.2, fy_px: 1726.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 84.7403524, lat_deg: -49.2663713, height_m: 28.7, yaw_deg: 83.7, pitch_deg: 5.1,
  fx_px: 2274.4, fy_px: 2274.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 84.7417365, lat_deg: -49.2641541, height_m: 34.9, yaw_deg: 126.3, pitch_deg: 4.4,
  fx_px: 609.6, fy_px: 609.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 84.7372637, lat_deg: -49.2697996, height_m: 21.2, yaw_deg: 124.2, pitch_deg: 6.2,
  fx_px: 1373.6, fy_px: 1373.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 84.7423442, lat_deg: -49.2631849, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 84.7445204, lat_deg: -49.2643703, height_m: 6.7}
- {type: lidar, name: lidar_3, lon_deg: 84.7443438, lat_deg: -49.2643027, height_m: 6.2}
- {type: lidar, name: lidar_4, lon_deg: 84.7427614, lat_deg: -49.261959, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: 84.7428175, lat_deg: -49.2614237, height_m: 6.5}
- {type: lidar, name: lidar_6, lon_deg: 84.7432194, lat_deg: -49.260673, height_m: 5.1}
- {type: lidar, name: lidar_7, lon_deg: 84.7418318, lat_deg: -49.2641719, height_m: 7.1}
- {type: lidar, name: lidar_8, lon_deg: 84.7408387, lat_deg: -49.2657806, height_m: 4.8}
