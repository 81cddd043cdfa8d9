# Generated site 96 (seed 1): basin harbour, coast facing 316 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-096
description: 'Generated site 96 (seed 1): basin harbour, coast facing 316 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 119.1168822, lat_deg: -36.7478677}
land_file: gen-s1-096_land.geojson
domain: {lon_min_deg: 119.1053421, lat_min_deg: -36.7557585, lon_max_deg: 119.1284199, lat_max_deg: -36.7399759}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 295.1
    points:
    - [119.1161824, -36.7519295]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 119.1247277, lat_deg: -36.7468812, height_m: 23.7, yaw_deg: 321.1, pitch_deg: 3.7,
  fx_px: 473.1, fy_px: 473.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 119.124765, lat_deg: -36.7470478, height_m: 26.6, yaw_deg: 312.6, pitch_deg: 4.1,
  fx_px: 508.4, fy_px: 508.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 119.1212063, lat_deg: -36.7503819, height_m: 25.7, yaw_deg: 325.6, pitch_deg: 4.0,
  fx_px: 471.9, fy_px: 471.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 119.1261189, lat_deg: -36.7461032, height_m: 9.3, yaw_deg: 325.9, pitch_deg: 1.4,
  fx_px: 1209.7, fy_px: 1209.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 119.1136647, lat_deg: -36.7517049, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 119.1133036, lat_deg: -36.7520363, height_m: 6.6}
