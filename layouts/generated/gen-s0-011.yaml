# Generated site 11 (seed 0): basin harbour, coast facing 252 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-011
description: 'Generated site 11 (seed 0): basin harbour, coast facing 252 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -116.2959613, lat_deg: -15.2816477}
land_file: gen-s0-011_land.geojson
domain: {lon_min_deg: -116.3048597, lat_min_deg: -15.2914688, lon_max_deg: -116.2870638, lat_max_deg: -15.2718263}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 292.1
    points:
    - [-116.2933531, -15.2852337]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -116.2921359, lat_deg: -15.2839953, height_m: 18.5, yaw_deg: 260.5, pitch_deg: 1.6,
  fx_px: 550.9, fy_px: 550.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -116.293467, lat_deg: -15.2804859, height_m: 26.9, yaw_deg: 241.5, pitch_deg: 7.0,
  fx_px: 486.8, fy_px: 486.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -116.2911693, lat_deg: -15.2872224, height_m: 19.5, yaw_deg: 236.6, pitch_deg: 3.0,
  fx_px: 495.4, fy_px: 495.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -116.2943532, lat_deg: -15.2778364, height_m: 11.2, yaw_deg: 235.7, pitch_deg: 3.5,
  fx_px: 521.0, fy_px: 521.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -116.2952523, lat_deg: -15.2748106, height_m: 23.7, yaw_deg: 257.5, pitch_deg: 5.8,
  fx_px: 1711.3, fy_px: 1711.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -116.2945363, lat_deg: -15.2872565, height_m: 4.5}
