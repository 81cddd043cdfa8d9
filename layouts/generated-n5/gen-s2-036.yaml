# Generated site 36 (seed 2): basin harbour, coast facing 165 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-036
description: 'Generated site 36 (seed 2): basin harbour, coast facing 165 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -94.3584233, lat_deg: -35.4125399}
land_file: gen-s2-036_land.geojson
domain: {lon_min_deg: -94.3692898, lat_min_deg: -35.4195649, lon_max_deg: -94.3475587, lat_max_deg: -35.4055139}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 285.9
    points:
    - [-94.3564999, -35.4122583]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -94.3545863, lat_deg: -35.4105784, height_m: 21.8, yaw_deg: 188.7, pitch_deg: 4.4,
  fx_px: 1257.0, fy_px: 1257.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -94.3598542, lat_deg: -35.4108253, height_m: 20.9, yaw_deg: 142.5, pitch_deg: 3.8,
  fx_px: 2581.3, fy_px: 2581.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -94.3555572, lat_deg: -35.4107013, height_m: 33.3, yaw_deg: 132.1, pitch_deg: 1.9,
  fx_px: 567.1, fy_px: 567.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -94.3544537, lat_deg: -35.413844, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -94.3551097, lat_deg: -35.4140286, height_m: 7.0}
