# Generated site 46 (seed 1): basin harbour, coast facing 55 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-046
description: 'Generated site 46 (seed 1): basin harbour, coast facing 55 deg, 11 camera(s) and 5 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -23.3898708, lat_deg: -19.470921}
land_file: gen-s1-046_land.geojson
domain: {lon_min_deg: -23.3991558, lat_min_deg: -19.4780874, lon_max_deg: -23.3805866, lat_max_deg: -19.4637542}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 301.9
    points:
    - [-23.3903055, -19.4706682]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -23.3885252, lat_deg: -19.4754518, height_m: 24.2, yaw_deg: 37.3, pitch_deg: 7.5,
  fx_px: 1537.3, fy_px: 1537.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -23.3885685, lat_deg: -19.4753525, height_m: 22.0, yaw_deg: 29.0, pitch_deg: 7.5,
  fx_px: 1617.3, fy_px: 1617.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -23.3886855, lat_deg: -19.4755348, height_m: 26.6, yaw_deg: 30.3, pitch_deg: 8.0,
  fx_px: 1690.9, fy_px: 1690.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -23.3882217, lat_deg: -19.4757023, height_m: 26.2, yaw_deg: 34.0, pitch_deg: 7.9,
  fx_px: 1706.1, fy_px: 1706.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -23.3898397, lat_deg: -19.4732842, height_m: 8.7, yaw_deg: 86.3, pitch_deg: 7.3,
  fx_px: 644.8, fy_px: 644.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -23.3902337, lat_deg: -19.4734582, height_m: 8.0, yaw_deg: 76.4, pitch_deg: 6.5,
  fx_px: 582.3, fy_px: 582.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -23.3908776, lat_deg: -19.4723708, height_m: 15.9, yaw_deg: 76.2, pitch_deg: 7.5,
  fx_px: 1549.0, fy_px: 1549.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -23.3931278, lat_deg: -19.4705257, height_m: 32.6, yaw_deg: 60.9, pitch_deg: 1.5,
  fx_px: 1625.2, fy_px: 1625.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -23.3947072, lat_deg: -19.4683861, height_m: 33.1, yaw_deg: 21.2, pitch_deg: 5.5,
  fx_px: 1158.3, fy_px: 1158.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -23.3942259, lat_deg: -19.4691833, height_m: 25.7, yaw_deg: 55.7, pitch_deg: 5.0,
  fx_px: 1813.0, fy_px: 1813.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -23.3909425, lat_deg: -19.4724636, height_m: 23.3, yaw_deg: 80.9, pitch_deg: 1.6,
  fx_px: 1483.9, fy_px: 1483.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -23.3891433, lat_deg: -19.4686828, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -23.389419, lat_deg: -19.4683731, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: -23.3904398, lat_deg: -19.4727549, height_m: 6.6}
- {type: lidar, name: lidar_4, lon_deg: -23.3910576, lat_deg: -19.4722181, height_m: 6.8}
- {type: lidar, name: lidar_5, lon_deg: -23.391036, lat_deg: -19.4723713, height_m: 6.0}
