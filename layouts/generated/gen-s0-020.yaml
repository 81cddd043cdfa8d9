# Generated site 20 (seed 0): open harbour, coast facing 307 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-020
description: 'Generated site 20 (seed 0): open harbour, coast facing 307 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -126.4569334, lat_deg: -42.6021272}
land_file: gen-s0-020_land.geojson
domain: {lon_min_deg: -126.4710689, lat_min_deg: -42.609929, lon_max_deg: -126.4428014, lat_max_deg: -42.5943235}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 216.3
    points:
    - [-126.4514409, -42.6022347]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -126.4520317, lat_deg: -42.6046106, height_m: 12.9, yaw_deg: 293.6, pitch_deg: 2.0,
  fx_px: 672.6, fy_px: 672.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -126.4458613, lat_deg: -42.5997684, height_m: 27.1, yaw_deg: 331.6, pitch_deg: 2.9,
  fx_px: 1621.5, fy_px: 1621.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -126.4517162, lat_deg: -42.6036587, height_m: 32.9, yaw_deg: 321.8, pitch_deg: 7.3,
  fx_px: 647.0, fy_px: 647.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -126.4458932, lat_deg: -42.5998117, height_m: 14.9, yaw_deg: 321.7, pitch_deg: 1.5,
  fx_px: 2314.0, fy_px: 2314.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -126.451341, lat_deg: -42.603125, height_m: 17.1, yaw_deg: 279.7, pitch_deg: 1.6,
  fx_px: 1768.7, fy_px: 1768.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -126.4511438, lat_deg: -42.6030807, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: -126.4520549, lat_deg: -42.6018893, height_m: 5.9}
