# Generated site 72 (seed 1): open harbour, coast facing 351 deg, 11 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-072
description: 'Generated site 72 (seed 1): open harbour, coast facing 351 deg, 11 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -70.3479861, lat_deg: -15.3977884}
land_file: gen-s1-072_land.geojson
domain: {lon_min_deg: -70.3564897, lat_min_deg: -15.4064416, lon_max_deg: -70.3394832, lat_max_deg: -15.3891348}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.6
    points:
    - [-70.3437598, -15.3997218]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -70.3486748, lat_deg: -15.40057, height_m: 17.7, yaw_deg: 327.1, pitch_deg: 7.8,
  fx_px: 2430.9, fy_px: 2430.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -70.3481401, lat_deg: -15.4007282, height_m: 20.0, yaw_deg: 318.0, pitch_deg: 7.0,
  fx_px: 1925.4, fy_px: 1925.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -70.3487468, lat_deg: -15.4006744, height_m: 19.8, yaw_deg: 317.4, pitch_deg: 7.3,
  fx_px: 2149.3, fy_px: 2149.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -70.3487664, lat_deg: -15.4005864, height_m: 15.5, yaw_deg: 320.4, pitch_deg: 8.0,
  fx_px: 2133.4, fy_px: 2133.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -70.3525913, lat_deg: -15.4015686, height_m: 8.7, yaw_deg: 346.6, pitch_deg: 1.0,
  fx_px: 2342.5, fy_px: 2342.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -70.3521075, lat_deg: -15.4016789, height_m: 10.1, yaw_deg: 359.7, pitch_deg: 1.7,
  fx_px: 2326.4, fy_px: 2326.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -70.3436524, lat_deg: -15.400562, height_m: 16.8, yaw_deg: 321.1, pitch_deg: 7.5,
  fx_px: 1876.4, fy_px: 1876.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -70.3506402, lat_deg: -15.4015337, height_m: 25.2, yaw_deg: 338.4, pitch_deg: 6.4,
  fx_px: 730.0, fy_px: 730.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -70.3506813, lat_deg: -15.4015366, height_m: 21.6, yaw_deg: 340.7, pitch_deg: 7.5,
  fx_px: 699.4, fy_px: 699.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -70.3437982, lat_deg: -15.4005533, height_m: 12.2, yaw_deg: 10.3, pitch_deg: 5.5,
  fx_px: 2378.7, fy_px: 2378.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -70.3467048, lat_deg: -15.400545, height_m: 16.2, yaw_deg: 6.8, pitch_deg: 1.6,
  fx_px: 494.1, fy_px: 494.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -70.3400846, lat_deg: -15.399541, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -70.3438617, lat_deg: -15.3991187, height_m: 5.2}
- {type: lidar, name: lidar_3, lon_deg: -70.3438205, lat_deg: -15.3991427, height_m: 4.3}
- {type: lidar, name: lidar_4, lon_deg: -70.3438445, lat_deg: -15.3994524, height_m: 5.5}
- {type: lidar, name: lidar_5, lon_deg: -70.3424295, lat_deg: -15.3996119, height_m: 6.1}
- {type: lidar, name: lidar_6, lon_deg: -70.3442838, lat_deg: -15.4008189, height_m: 7.0}
