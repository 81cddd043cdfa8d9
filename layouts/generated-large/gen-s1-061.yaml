# Generated site 61 (seed 1): basin harbour, coast facing 140 deg, 7 camera(s) and 2 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-061
description: 'Generated site 61 (seed 1): basin harbour, coast facing 140 deg, 7 camera(s) and 2 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -59.2964489, lat_deg: 25.7509531}
land_file: gen-s1-061_land.geojson
domain: {lon_min_deg: -59.3079879, lat_min_deg: 25.7446077, lon_max_deg: -59.2849087, lat_max_deg: 25.7572976}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 253.3
    points:
    - [-59.2957087, 25.7539964]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -59.3031189, lat_deg: 25.7505472, height_m: 17.3, yaw_deg: 165.7, pitch_deg: 6.7,
  fx_px: 473.9, fy_px: 473.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -59.3032888, lat_deg: 25.7503297, height_m: 18.9, yaw_deg: 174.4, pitch_deg: 7.6,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -59.2955416, lat_deg: 25.7563867, height_m: 26.0, yaw_deg: 114.8, pitch_deg: 5.3,
  fx_px: 2317.7, fy_px: 2317.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -59.2956864, lat_deg: 25.756285, height_m: 27.3, yaw_deg: 110.7, pitch_deg: 4.6,
  fx_px: 2088.8, fy_px: 2088.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -59.2960713, lat_deg: 25.7557514, height_m: 31.3, yaw_deg: 171.6, pitch_deg: 3.5,
  fx_px: 463.0, fy_px: 463.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -59.296944, lat_deg: 25.7544341, height_m: 20.4, yaw_deg: 118.8, pitch_deg: 3.9,
  fx_px: 1959.6, fy_px: 1959.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -59.3008428, lat_deg: 25.7527896, height_m: 22.9, yaw_deg: 155.6, pitch_deg: 7.3,
  fx_px: 1935.7, fy_px: 1935.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -59.2940305, lat_deg: 25.7532798, height_m: 6.1}
- {type: lidar, name: lidar_2, lon_deg: -59.2935526, lat_deg: 25.7536896, height_m: 4.3}
