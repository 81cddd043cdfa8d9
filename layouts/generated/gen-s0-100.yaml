# Generated site 100 (seed 0): open harbour, coast facing 112 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-100
description: 'Generated site 100 (seed 0): open harbour, coast facing 112 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -96.2201632, lat_deg: -11.9268431}
land_file: gen-s0-100_land.geojson
domain: {lon_min_deg: -96.231242, lat_min_deg: -11.9352075, lon_max_deg: -96.2090851, lat_max_deg: -11.9184782}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 249.6
    points:
    - [-96.2202769, -11.9254475]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -96.2223188, lat_deg: -11.9276549, height_m: 8.7, yaw_deg: 110.4, pitch_deg: 5.8,
  fx_px: 2244.2, fy_px: 2244.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -96.2208033, lat_deg: -11.9236565, height_m: 13.5, yaw_deg: 126.2, pitch_deg: 4.9,
  fx_px: 636.2, fy_px: 636.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -96.2209851, lat_deg: -11.9243239, height_m: 34.3, yaw_deg: 87.5, pitch_deg: 6.2,
  fx_px: 1853.5, fy_px: 1853.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -96.2236035, lat_deg: -11.9299247, height_m: 18.7, yaw_deg: 132.8, pitch_deg: 4.1,
  fx_px: 488.6, fy_px: 488.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -96.2194566, lat_deg: -11.9257786, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: -96.2209988, lat_deg: -11.92457, height_m: 7.5}
