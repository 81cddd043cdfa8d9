# Generated site 48 (seed 1): estuary harbour, coast facing 327 deg, 9 camera(s) and 5 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-048
description: 'Generated site 48 (seed 1): estuary harbour, coast facing 327 deg, 9 camera(s) and 5 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -161.5547793, lat_deg: 34.8626654}
land_file: gen-s1-048_land.geojson
domain: {lon_min_deg: -161.5648314, lat_min_deg: 34.8541972, lon_max_deg: -161.5447252, lat_max_deg: 34.8711329}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 186.6
    points:
    - [-161.5561386, 34.8597645]
    - [-161.5321311, 34.8297388]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -161.5452541, lat_deg: 34.8640258, height_m: 28.4, yaw_deg: 334.6, pitch_deg: 2.7,
  fx_px: 745.5, fy_px: 745.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -161.5451338, lat_deg: 34.8639637, height_m: 29.2, yaw_deg: 337.7, pitch_deg: 3.2,
  fx_px: 731.5, fy_px: 731.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -161.5455233, lat_deg: 34.8639596, height_m: 28.3, yaw_deg: 333.7, pitch_deg: 2.5,
  fx_px: 1333.9, fy_px: 1333.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -161.5517859, lat_deg: 34.8594986, height_m: 25.0, yaw_deg: 359.4, pitch_deg: 4.9,
  fx_px: 1251.3, fy_px: 1251.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -161.5583906, lat_deg: 34.8564032, height_m: 27.5, yaw_deg: 350.4, pitch_deg: 7.0,
  fx_px: 1494.5, fy_px: 1494.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -161.5507701, lat_deg: 34.8600459, height_m: 31.7, yaw_deg: 324.9, pitch_deg: 1.9,
  fx_px: 1518.1, fy_px: 1518.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -161.5599911, lat_deg: 34.8557704, height_m: 16.6, yaw_deg: 1.1, pitch_deg: 6.5,
  fx_px: 736.6, fy_px: 736.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -161.5467487, lat_deg: 34.8626806, height_m: 32.8, yaw_deg: 315.4, pitch_deg: 7.2,
  fx_px: 2460.5, fy_px: 2460.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -161.5510753, lat_deg: 34.8597007, height_m: 13.3, yaw_deg: 305.7, pitch_deg: 4.1,
  fx_px: 1289.0, fy_px: 1289.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -161.5570455, lat_deg: 34.8590233, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -161.5527293, lat_deg: 34.8574934, height_m: 5.6}
- {type: lidar, name: lidar_3, lon_deg: -161.5549547, lat_deg: 34.8601596, height_m: 5.2}
- {type: lidar, name: lidar_4, lon_deg: -161.5521718, lat_deg: 34.8594047, height_m: 7.2}
- {type: lidar, name: lidar_5, lon_deg: -161.5520429, lat_deg: 34.8593944, height_m: 7.8}
