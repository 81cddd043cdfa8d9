# Generated site 98 (seed 2): estuary harbour, coast facing 327 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-098
description: 'Generated site 98 (seed 2): estuary harbour, coast facing 327 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -127.1081627, lat_deg: -15.1384578}
land_file: gen-s2-098_land.geojson
domain: {lon_min_deg: -127.11719, lat_min_deg: -15.1479733, lon_max_deg: -127.0991363, lat_max_deg: -15.1289419}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.9
    points:
    - [-127.1093193, -15.1384512]
    - [-127.086787, -15.1727653]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -127.1100075, lat_deg: -15.1422239, height_m: 9.3, yaw_deg: 355.3, pitch_deg: 5.9,
  fx_px: 1394.1, fy_px: 1394.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -127.1049778, lat_deg: -15.1385337, height_m: 9.4, yaw_deg: 334.6, pitch_deg: 4.4,
  fx_px: 1275.1, fy_px: 1275.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -127.1128794, lat_deg: -15.1445002, height_m: 12.4, yaw_deg: 0.8, pitch_deg: 2.1,
  fx_px: 531.3, fy_px: 531.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -127.108585, lat_deg: -15.1382429, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -127.1064196, lat_deg: -15.1413898, height_m: 4.1}
