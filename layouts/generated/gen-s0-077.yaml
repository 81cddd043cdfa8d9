# Generated site 77 (seed 0): basin harbour, coast facing 203 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-077
description: 'Generated site 77 (seed 0): basin harbour, coast facing 203 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 92.0598796, lat_deg: -14.5022996}
land_file: gen-s0-077_land.geojson
domain: {lon_min_deg: 92.0498788, lat_min_deg: -14.509156, lon_max_deg: 92.0698799, lat_max_deg: -14.4954429}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 322.9
    points:
    - [92.0588652, -14.5008116]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 92.0618544, lat_deg: -14.5000151, height_m: 24.9, yaw_deg: 191.1, pitch_deg: 1.6,
  fx_px: 611.8, fy_px: 611.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 92.065736, lat_deg: -14.5013155, height_m: 27.8, yaw_deg: 231.4, pitch_deg: 7.5,
  fx_px: 1153.6, fy_px: 1153.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 92.0636158, lat_deg: -14.5002872, height_m: 16.7, yaw_deg: 179.8, pitch_deg: 4.5,
  fx_px: 553.5, fy_px: 553.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 92.0597604, lat_deg: -14.4992128, height_m: 17.6, yaw_deg: 184.2, pitch_deg: 6.3,
  fx_px: 1852.5, fy_px: 1852.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 92.0569024, lat_deg: -14.4974483, height_m: 21.4, yaw_deg: 171.1, pitch_deg: 3.4,
  fx_px: 1506.9, fy_px: 1506.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 92.0597674, lat_deg: -14.5032662, height_m: 7.5}
