# Generated site 37 (seed 0): open harbour, coast facing 203 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-037
description: 'Generated site 37 (seed 0): open harbour, coast facing 203 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -120.7357625, lat_deg: -7.8394379}
land_file: gen-s0-037_land.geojson
domain: {lon_min_deg: -120.7452364, lat_min_deg: -7.8475248, lon_max_deg: -120.7262889, lat_max_deg: -7.8313509}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 210.1
    points:
    - [-120.7386544, -7.837077]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -120.7375532, lat_deg: -7.8370712, height_m: 15.6, yaw_deg: 180.7, pitch_deg: 4.2,
  fx_px: 2427.1, fy_px: 2427.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -120.7401084, lat_deg: -7.8355923, height_m: 15.6, yaw_deg: 190.9, pitch_deg: 5.3,
  fx_px: 693.8, fy_px: 693.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -120.7360938, lat_deg: -7.8378103, height_m: 30.1, yaw_deg: 231.0, pitch_deg: 6.6,
  fx_px: 1307.7, fy_px: 1307.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -120.7301652, lat_deg: -7.8404516, height_m: 23.8, yaw_deg: 172.6, pitch_deg: 5.9,
  fx_px: 2433.2, fy_px: 2433.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -120.7388589, lat_deg: -7.8375517, height_m: 7.5}
