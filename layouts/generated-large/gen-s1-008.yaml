# Generated site 8 (seed 1): basin harbour, coast facing 280 deg, 18 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-008
description: 'Generated site 8 (seed 1): basin harbour, coast facing 280 deg, 18 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 156.3825416, lat_deg: 21.4474245}
land_file: gen-s1-008_land.geojson
domain: {lon_min_deg: 156.3724248, lat_min_deg: 21.4385198, lon_max_deg: 156.3926596, lat_max_deg: 21.4563287}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 309.3
    points:
    - [156.3823439, 21.4468696]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 156.3836224, lat_deg: 21.443022, height_m: 23.4, yaw_deg: 310.2, pitch_deg: 5.4,
  fx_px: 2182.1, fy_px: 2182.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 156.3838337, lat_deg: 21.4430942, height_m: 23.6, yaw_deg: 311.2, pitch_deg: 4.5,
  fx_px: 1931.8, fy_px: 1931.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 156.3835693, lat_deg: 21.4429303, height_m: 22.4, yaw_deg: 306.8, pitch_deg: 5.2,
  fx_px: 2283.3, fy_px: 2283.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 156.3835893, lat_deg: 21.4429379, height_m: 24.2, yaw_deg: 304.7, pitch_deg: 4.6,
  fx_px: 2302.1, fy_px: 2302.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 156.38432, lat_deg: 21.4511962, height_m: 16.6, yaw_deg: 314.2, pitch_deg: 4.3,
  fx_px: 2325.9, fy_px: 2325.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 156.3843142, lat_deg: 21.4515486, height_m: 16.6, yaw_deg: 305.9, pitch_deg: 4.2,
  fx_px: 2465.2, fy_px: 2465.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 156.3844514, lat_deg: 21.4511557, height_m: 16.5, yaw_deg: 307.8, pitch_deg: 3.6,
  fx_px: 2233.9, fy_px: 2233.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 156.384703, lat_deg: 21.4514946, height_m: 16.3, yaw_deg: 303.1, pitch_deg: 3.6,
  fx_px: 2229.9, fy_px: 2229.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 156.3835427, lat_deg: 21.4427097, height_m: 25.2, yaw_deg: 293.4, pitch_deg: 2.4,
  fx_px: 1508.5, fy_px: 1508.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 156.3839053, lat_deg: 21.4450543, height_m: 13.0, yaw_deg: 258.1, pitch_deg: 1.3,
  fx_px: 1151.0, fy_px: 1151.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 156.3840851, lat_deg: 21.4490595, height_m: 12.9, yaw_deg: 287.9, pitch_deg: 4.4,
  fx_px: 468.5, fy_px: 468.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 156.3831762, lat_deg: 21.4410413, height_m: 16.8, yaw_deg: 269.2, pitch_deg: 4.7,
  fx_px: 1176.1, fy_px: 1176.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 156.3839425, lat_deg: 21.4449011, height_m: 27.9, yaw_deg: 297.5, pitch_deg: 1.5,
  fx_px: 647.0, fy_px: 647.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 156.384338, lat_deg: 21.4510034, height_m: 17.2, yaw_deg: 282.7, pitch_deg: 1.5,
  fx_px: 450.5, fy_px: 450.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 156.3838564, lat_deg: 21.4474826, height_m: 12.4, yaw_deg: 306.9, pitch_deg: 2.0,
  fx_px: 2046.3, fy_px: 2046.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 156.383842, lat_deg: 21.4442981, height_m: 10.1, yaw_deg: 254.6, pitch_deg: 7.4,
  fx_px: 2391.5, fy_px: 2391.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 156.3840107, lat_deg: 21.4481516, height_m: 8.4, yaw_deg: 274.4, pitch_deg: 4.7,
  fx_px: 525.5, fy_px: 525.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 156.3836248, lat_deg: 21.4427729, height_m: 33.7, yaw_deg: 261.7, pitch_deg: 1.4,
  fx_px: 483.6, fy_px: 483.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 156.3802913, lat_deg: 21.4462249, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: 156.3803653, lat_deg: 21.4465092, height_m: 7.7}
- {type: lidar, name: lidar_3, lon_deg: 156.3804073, lat_deg: 21.4466497, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: 156.3801813, lat_deg: 21.4454568, height_m: 7.3}
- {type: lidar, name: lidar_5, lon_deg: 156.3838771, lat_deg: 21.4472919, height_m: 7.0}
- {type: lidar, name: lidar_6, lon_deg: 156.3838404, lat_deg: 21.4474009, height_m: 7.0}
