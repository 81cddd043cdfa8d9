# Generated site 170 (seed 2): basin harbour, coast facing 129 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-170
description: 'Generated site 170 (seed 2): basin harbour, coast facing 129 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 76.500623, lat_deg: -50.6437733}
land_file: gen-s2-170_land.geojson
domain: {lon_min_deg: 76.4870939, lat_min_deg: -50.6526985, lon_max_deg: 76.514147, lat_max_deg: -50.6348465}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 264.2
    points:
    - [76.4996749, -50.6407665]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 76.5045181, lat_deg: -50.6353115, height_m: 28.8, yaw_deg: 141.4, pitch_deg: 6.8,
  fx_px: 715.5, fy_px: 715.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 76.502468, lat_deg: -50.637305, height_m: 34.4, yaw_deg: 134.9, pitch_deg: 3.8,
  fx_px: 2179.8, fy_px: 2179.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 76.4891305, lat_deg: -50.6478388, height_m: 22.6, yaw_deg: 111.3, pitch_deg: 7.1,
  fx_px: 1407.0, fy_px: 1407.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 76.5022045, lat_deg: -50.640952, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 76.5028204, lat_deg: -50.6404133, height_m: 5.6}
