# Generated site 2 (seed 1): estuary harbour, coast facing 18 deg, 14 camera(s) and 7 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-002
description: 'Generated site 2 (seed 1): estuary harbour, coast facing 18 deg, 14 camera(s) and 7 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -24.8824845, lat_deg: -9.6001045}
land_file: gen-s1-002_land.geojson
domain: {lon_min_deg: -24.8916931, lat_min_deg: -9.6094056, lon_max_deg: -24.8732764, lat_max_deg: -9.5908031}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 199.1
    points:
    - [-24.882394, -9.60213]
    - [-24.8944918, -9.6392765]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -24.8865266, lat_deg: -9.6035041, height_m: 14.5, yaw_deg: 52.0, pitch_deg: 4.3,
  fx_px: 540.1, fy_px: 540.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -24.8867907, lat_deg: -9.6037752, height_m: 14.5, yaw_deg: 39.9, pitch_deg: 5.2,
  fx_px: 462.6, fy_px: 462.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -24.8865201, lat_deg: -9.6035495, height_m: 15.7, yaw_deg: 49.3, pitch_deg: 5.2,
  fx_px: 531.4, fy_px: 531.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -24.8866352, lat_deg: -9.6035755, height_m: 14.9, yaw_deg: 41.8, pitch_deg: 5.1,
  fx_px: 571.9, fy_px: 571.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -24.8892505, lat_deg: -9.603286, height_m: 16.4, yaw_deg: 354.9, pitch_deg: 3.5,
  fx_px: 2510.2, fy_px: 2510.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -24.8890282, lat_deg: -9.6032735, height_m: 17.3, yaw_deg: 6.4, pitch_deg: 2.7,
  fx_px: 2096.8, fy_px: 2096.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -24.8795217, lat_deg: -9.6058632, height_m: 14.0, yaw_deg: 34.0, pitch_deg: 1.2,
  fx_px: 588.1, fy_px: 588.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -24.8788829, lat_deg: -9.6062011, height_m: 24.4, yaw_deg: 41.3, pitch_deg: 1.2,
  fx_px: 2005.5, fy_px: 2005.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -24.8860964, lat_deg: -9.6035219, height_m: 21.2, yaw_deg: 24.3, pitch_deg: 6.1,
  fx_px: 2032.5, fy_px: 2032.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -24.8851965, lat_deg: -9.603542, height_m: 25.9, yaw_deg: 348.5, pitch_deg: 2.6,
  fx_px: 1691.9, fy_px: 1691.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -24.8873518, lat_deg: -9.6035478, height_m: 28.7, yaw_deg: 18.8, pitch_deg: 1.3,
  fx_px: 506.9, fy_px: 506.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -24.8861065, lat_deg: -9.6035065, height_m: 32.8, yaw_deg: 29.6, pitch_deg: 7.8,
  fx_px: 474.1, fy_px: 474.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -24.8890754, lat_deg: -9.6032473, height_m: 28.5, yaw_deg: 16.9, pitch_deg: 4.1,
  fx_px: 681.8, fy_px: 681.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -24.8817818, lat_deg: -9.6046358, height_m: 32.8, yaw_deg: 358.1, pitch_deg: 7.7,
  fx_px: 2249.4, fy_px: 2249.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -24.8835467, lat_deg: -9.6019788, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: -24.8836096, lat_deg: -9.6022211, height_m: 8.0}
- {type: lidar, name: lidar_3, lon_deg: -24.8822202, lat_deg: -9.6055379, height_m: 5.8}
- {type: lidar, name: lidar_4, lon_deg: -24.8813701, lat_deg: -9.6026769, height_m: 5.7}
- {type: lidar, name: lidar_5, lon_deg: -24.8804557, lat_deg: -9.6052325, height_m: 5.6}
- {type: lidar, name: lidar_6, lon_deg: -24.8806925, lat_deg: -9.6053636, height_m: 5.4}
- {type: lidar, name: lidar_7, lon_deg: -24.8797646, lat_deg: -9.605608, height_m: 6.4}
