# Generated site 194 (seed 2): open harbour, coast facing 145 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-194
description: 'Generated site 194 (seed 2): open harbour, coast facing 145 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 63.8119388, lat_deg: 47.6692941}
land_file: gen-s2-194_land.geojson
domain: {lon_min_deg: 63.799828, lat_min_deg: 47.6596022, lon_max_deg: 63.824054, lat_max_deg: 47.6789848}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 252.1
    points:
    - [63.8120177, 47.6732668]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 63.8095281, lat_deg: 47.673595, height_m: 22.2, yaw_deg: 118.1, pitch_deg: 5.5,
  fx_px: 2314.8, fy_px: 2314.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 63.8101258, lat_deg: 47.6737545, height_m: 28.5, yaw_deg: 132.3, pitch_deg: 3.0,
  fx_px: 694.6, fy_px: 694.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 63.8079618, lat_deg: 47.6729015, height_m: 26.5, yaw_deg: 167.8, pitch_deg: 4.3,
  fx_px: 460.2, fy_px: 460.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 63.8127808, lat_deg: 47.6725395, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: 63.8118064, lat_deg: 47.6744015, height_m: 5.7}
