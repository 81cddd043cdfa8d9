# Generated site 148 (seed 2): basin harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-148
description: 'Generated site 148 (seed 2): basin harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -168.0526337, lat_deg: 23.9830213}
land_file: gen-s2-148_land.geojson
domain: {lon_min_deg: -168.0625915, lat_min_deg: 23.9732311, lon_max_deg: -168.0426744, lat_max_deg: 23.9928108}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.7
    points:
    - [-168.0533749, 23.9806032]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -168.0472789, lat_deg: 23.9800339, height_m: 17.9, yaw_deg: 320.3, pitch_deg: 7.3,
  fx_px: 2438.4, fy_px: 2438.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -168.0575616, lat_deg: 23.9790228, height_m: 16.7, yaw_deg: 343.9, pitch_deg: 2.6,
  fx_px: 530.1, fy_px: 530.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -168.0483994, lat_deg: 23.9800949, height_m: 11.7, yaw_deg: 327.6, pitch_deg: 7.8,
  fx_px: 597.4, fy_px: 597.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -168.0548626, lat_deg: 23.9818097, height_m: 5.2}
- {type: lidar, name: lidar_2, lon_deg: -168.0554657, lat_deg: 23.9817269, height_m: 5.9}
