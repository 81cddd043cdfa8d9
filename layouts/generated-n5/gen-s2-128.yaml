# Generated site 128 (seed 2): basin harbour, coast facing 155 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-128
description: 'Generated site 128 (seed 2): basin harbour, coast facing 155 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 0.5404267, lat_deg: -9.0065257}
land_file: gen-s2-128_land.geojson
domain: {lon_min_deg: 0.5306698, lat_min_deg: -9.0154632, lon_max_deg: 0.550183, lat_max_deg: -8.9975878}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 317.8
    points:
    - [0.5408943, -9.0053103]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 0.5430875, lat_deg: -9.0021887, height_m: 24.1, yaw_deg: 126.5, pitch_deg: 1.7,
  fx_px: 1644.4, fy_px: 1644.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 0.5391292, lat_deg: -9.0045061, height_m: 27.3, yaw_deg: 125.5, pitch_deg: 7.2,
  fx_px: 1706.7, fy_px: 1706.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 0.5378175, lat_deg: -9.0054465, height_m: 16.0, yaw_deg: 121.2, pitch_deg: 3.2,
  fx_px: 1526.6, fy_px: 1526.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 0.5432928, lat_deg: -9.0062202, height_m: 8.0}
- {type: lidar, name: lidar_2, lon_deg: 0.5428425, lat_deg: -9.0064663, height_m: 6.0}
