# Generated site 180 (seed 0): open harbour, coast facing 241 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-180
description: 'Generated site 180 (seed 0): open harbour, coast facing 241 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -74.8366459, lat_deg: -2.759293}
land_file: gen-s0-180_land.geojson
domain: {lon_min_deg: -74.8471375, lat_min_deg: -2.7679916, lon_max_deg: -74.8261545, lat_max_deg: -2.7505944}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 264.4
    points:
    - [-74.8323285, -2.7617731]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -74.8323644, lat_deg: -2.7598153, height_m: 34.4, yaw_deg: 226.2, pitch_deg: 1.3,
  fx_px: 760.4, fy_px: 760.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -74.8372484, lat_deg: -2.7521248, height_m: 25.3, yaw_deg: 237.0, pitch_deg: 1.2,
  fx_px: 659.4, fy_px: 659.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -74.8354908, lat_deg: -2.7531321, height_m: 30.9, yaw_deg: 253.7, pitch_deg: 7.6,
  fx_px: 1411.8, fy_px: 1411.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -74.8310881, lat_deg: -2.7617004, height_m: 7.6}
