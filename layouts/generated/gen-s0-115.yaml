# Generated site 115 (seed 0): basin harbour, coast facing 304 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-115
description: 'Generated site 115 (seed 0): basin harbour, coast facing 304 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 77.9812236, lat_deg: 44.9131579}
land_file: gen-s0-115_land.geojson
domain: {lon_min_deg: 77.9672518, lat_min_deg: 44.9060175, lon_max_deg: 77.9951989, lat_max_deg: 44.9202966}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 250.9
    points:
    - [77.9857394, 44.9111415]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 77.9908885, lat_deg: 44.9134069, height_m: 26.9, yaw_deg: 334.2, pitch_deg: 6.5,
  fx_px: 510.2, fy_px: 510.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 77.9853929, lat_deg: 44.9083633, height_m: 25.7, yaw_deg: 292.5, pitch_deg: 4.2,
  fx_px: 1403.8, fy_px: 1403.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 77.9849626, lat_deg: 44.9081681, height_m: 17.7, yaw_deg: 318.9, pitch_deg: 6.8,
  fx_px: 496.8, fy_px: 496.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 77.9863206, lat_deg: 44.909157, height_m: 28.9, yaw_deg: 331.5, pitch_deg: 2.2,
  fx_px: 1997.7, fy_px: 1997.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 77.9914294, lat_deg: 44.9142534, height_m: 23.5, yaw_deg: 312.1, pitch_deg: 4.8,
  fx_px: 751.6, fy_px: 751.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 77.9875253, lat_deg: 44.9116323, height_m: 18.7, yaw_deg: 293.6, pitch_deg: 6.5,
  fx_px: 1456.6, fy_px: 1456.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 77.9900326, lat_deg: 44.9129397, height_m: 17.9, yaw_deg: 277.2, pitch_deg: 5.0,
  fx_px: 549.0, fy_px: 549.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 77.9830807, lat_deg: 44.9107589, height_m: 5.2}
