# Generated site 181 (seed 0): open harbour, coast facing 113 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-181
description: 'Generated site 181 (seed 0): open harbour, coast facing 113 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -26.0878504, lat_deg: 46.0590309}
land_file: gen-s0-181_land.geojson
domain: {lon_min_deg: -26.1037528, lat_min_deg: 46.0501426, lon_max_deg: -26.0719428, lat_max_deg: 46.0679169}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 261.4
    points:
    - [-26.089252, 46.0632768]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -26.0904321, lat_deg: 46.0643173, height_m: 33.9, yaw_deg: 87.2, pitch_deg: 7.8,
  fx_px: 687.6, fy_px: 687.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -26.0954428, lat_deg: 46.0580229, height_m: 13.9, yaw_deg: 128.2, pitch_deg: 1.3,
  fx_px: 1387.8, fy_px: 1387.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -26.0921766, lat_deg: 46.0624776, height_m: 18.9, yaw_deg: 84.3, pitch_deg: 6.2,
  fx_px: 1512.1, fy_px: 1512.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -26.0888908, lat_deg: 46.0667672, height_m: 20.2, yaw_deg: 85.2, pitch_deg: 4.8,
  fx_px: 1476.3, fy_px: 1476.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -26.0903876, lat_deg: 46.0642039, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -26.0879648, lat_deg: 46.0628919, height_m: 7.8}
