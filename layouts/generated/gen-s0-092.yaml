# Generated site 92 (seed 0): open harbour, coast facing 88 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-092
description: 'Generated site 92 (seed 0): open harbour, coast facing 88 deg, 6 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -47.7549623, lat_deg: 14.076231}
land_file: gen-s0-092_land.geojson
domain: {lon_min_deg: -47.7638286, lat_min_deg: 14.0685646, lon_max_deg: -47.7460954, lat_max_deg: 14.083897}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 202.8
    points:
    - [-47.7566291, 14.0769783]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -47.7571821, lat_deg: 14.0762484, height_m: 12.4, yaw_deg: 58.2, pitch_deg: 5.9,
  fx_px: 1443.3, fy_px: 1443.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -47.7575664, lat_deg: 14.0792417, height_m: 18.3, yaw_deg: 112.0, pitch_deg: 2.2,
  fx_px: 2416.3, fy_px: 2416.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -47.7573632, lat_deg: 14.0775636, height_m: 30.4, yaw_deg: 98.8, pitch_deg: 6.6,
  fx_px: 709.4, fy_px: 709.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -47.7572378, lat_deg: 14.0759821, height_m: 12.5, yaw_deg: 116.4, pitch_deg: 6.9,
  fx_px: 1520.1, fy_px: 1520.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -47.7575029, lat_deg: 14.0781491, height_m: 18.4, yaw_deg: 111.3, pitch_deg: 5.3,
  fx_px: 2379.9, fy_px: 2379.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -47.7573395, lat_deg: 14.0750242, height_m: 25.4, yaw_deg: 84.3, pitch_deg: 2.3,
  fx_px: 620.9, fy_px: 620.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -47.7561688, lat_deg: 14.0769972, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -47.7572329, lat_deg: 14.0774964, height_m: 6.6}
