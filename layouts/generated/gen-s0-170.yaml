# Generated site 170 (seed 0): basin harbour, coast facing 280 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-170
description: 'Generated site 170 (seed 0): basin harbour, coast facing 280 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -105.0893664, lat_deg: 18.9644392}
land_file: gen-s0-170_land.geojson
domain: {lon_min_deg: -105.1005223, lat_min_deg: 18.9571016, lon_max_deg: -105.0782095, lat_max_deg: 18.9717761}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 277.4
    points:
    - [-105.0861807, 18.9637398]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -105.085079, lat_deg: 18.9625635, height_m: 15.2, yaw_deg: 264.9, pitch_deg: 7.7,
  fx_px: 564.8, fy_px: 564.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -105.0851099, lat_deg: 18.9637245, height_m: 17.7, yaw_deg: 310.7, pitch_deg: 7.7,
  fx_px: 1915.3, fy_px: 1915.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -105.0855565, lat_deg: 18.9599157, height_m: 22.5, yaw_deg: 250.1, pitch_deg: 3.2,
  fx_px: 481.7, fy_px: 481.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -105.0849396, lat_deg: 18.9648706, height_m: 15.9, yaw_deg: 286.8, pitch_deg: 3.9,
  fx_px: 1352.5, fy_px: 1352.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -105.0846867, lat_deg: 18.9673932, height_m: 26.2, yaw_deg: 306.2, pitch_deg: 5.1,
  fx_px: 1499.8, fy_px: 1499.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -105.0844786, lat_deg: 18.9685683, height_m: 33.3, yaw_deg: 285.5, pitch_deg: 2.4,
  fx_px: 512.4, fy_px: 512.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -105.0858929, lat_deg: 18.9590598, height_m: 31.0, yaw_deg: 303.5, pitch_deg: 2.8,
  fx_px: 602.7, fy_px: 602.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -105.0876583, lat_deg: 18.9630088, height_m: 6.6}
