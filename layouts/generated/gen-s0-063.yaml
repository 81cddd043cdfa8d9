# Generated site 63 (seed 0): basin harbour, coast facing 210 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-063
description: 'Generated site 63 (seed 0): basin harbour, coast facing 210 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 149.9026059, lat_deg: -47.6993543}
land_file: gen-s0-063_land.geojson
domain: {lon_min_deg: 149.886498, lat_min_deg: -47.7088497, lon_max_deg: 149.9187079, lat_max_deg: -47.6898566}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 309.4
    points:
    - [149.9062825, -47.7000764]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 149.9042282, lat_deg: -47.6977081, height_m: 14.2, yaw_deg: 239.1, pitch_deg: 6.1,
  fx_px: 676.8, fy_px: 676.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 149.9047107, lat_deg: -47.6978619, height_m: 17.6, yaw_deg: 243.7, pitch_deg: 1.8,
  fx_px: 455.1, fy_px: 455.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 149.9079408, lat_deg: -47.6989636, height_m: 23.0, yaw_deg: 218.2, pitch_deg: 7.3,
  fx_px: 1279.9, fy_px: 1279.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 149.8953429, lat_deg: -47.693695, height_m: 28.4, yaw_deg: 183.2, pitch_deg: 6.0,
  fx_px: 463.2, fy_px: 463.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 149.8996141, lat_deg: -47.6950743, height_m: 28.4, yaw_deg: 219.5, pitch_deg: 7.7,
  fx_px: 1252.8, fy_px: 1252.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 149.9075511, lat_deg: -47.7023571, height_m: 4.6}
