# Generated site 121 (seed 2): open harbour, coast facing 46 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-121
description: 'Generated site 121 (seed 2): open harbour, coast facing 46 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 174.333356, lat_deg: 4.0998916}
land_file: gen-s2-121_land.geojson
domain: {lon_min_deg: 174.3244949, lat_min_deg: 4.092287, lon_max_deg: 174.3422173, lat_max_deg: 4.1074961}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 216.3
    points:
    - [174.3317971, 4.0961478]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 174.331495, lat_deg: 4.0953618, height_m: 27.1, yaw_deg: 52.3, pitch_deg: 3.0,
  fx_px: 711.3, fy_px: 711.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 174.3317135, lat_deg: 4.0951524, height_m: 18.4, yaw_deg: 61.5, pitch_deg: 4.8,
  fx_px: 1445.3, fy_px: 1445.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 174.325002, lat_deg: 4.1026711, height_m: 12.5, yaw_deg: 37.8, pitch_deg: 7.9,
  fx_px: 735.4, fy_px: 735.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 174.330928, lat_deg: 4.0960546, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: 174.332205, lat_deg: 4.0965473, height_m: 7.1}
