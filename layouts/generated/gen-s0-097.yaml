# Generated site 97 (seed 0): open harbour, coast facing 50 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-097
description: 'Generated site 97 (seed 0): open harbour, coast facing 50 deg, 6 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -91.8051635, lat_deg: -54.3699844}
land_file: gen-s0-097_land.geojson
domain: {lon_min_deg: -91.8231148, lat_min_deg: -54.3779728, lon_max_deg: -91.7872192, lat_max_deg: -54.3619934}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 270.2
    points:
    - [-91.8109336, -54.3713314]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -91.8110779, lat_deg: -54.3730353, height_m: 26.2, yaw_deg: 22.8, pitch_deg: 3.0,
  fx_px: 2475.3, fy_px: 2475.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -91.8090022, lat_deg: -54.3750215, height_m: 19.9, yaw_deg: 15.6, pitch_deg: 6.1,
  fx_px: 1760.5, fy_px: 1760.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -91.8128663, lat_deg: -54.3714426, height_m: 8.3, yaw_deg: 23.3, pitch_deg: 4.9,
  fx_px: 572.8, fy_px: 572.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -91.8162173, lat_deg: -54.3701012, height_m: 10.8, yaw_deg: 72.2, pitch_deg: 5.8,
  fx_px: 464.2, fy_px: 464.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -91.8074218, lat_deg: -54.375804, height_m: 33.3, yaw_deg: 83.3, pitch_deg: 1.1,
  fx_px: 583.4, fy_px: 583.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -91.816222, lat_deg: -54.3697855, height_m: 15.4, yaw_deg: 42.4, pitch_deg: 7.3,
  fx_px: 1650.8, fy_px: 1650.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -91.813059, lat_deg: -54.3716762, height_m: 7.6}
