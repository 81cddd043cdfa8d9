# Generated site 52 (seed 2): basin harbour, coast facing 244 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-052
description: 'Generated site 52 (seed 2): basin harbour, coast facing 244 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -81.4422782, lat_deg: 13.9631068}
land_file: gen-s2-052_land.geojson
domain: {lon_min_deg: -81.4514958, lat_min_deg: 13.9537746, lon_max_deg: -81.4330598, lat_max_deg: 13.9724385}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 289.6
    points:
    - [-81.4407439, 13.9656303]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -81.4352688, lat_deg: 13.9583678, height_m: 30.4, yaw_deg: 230.3, pitch_deg: 5.4,
  fx_px: 2027.3, fy_px: 2027.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -81.4395006, lat_deg: 13.9664664, height_m: 11.4, yaw_deg: 228.7, pitch_deg: 3.4,
  fx_px: 1852.9, fy_px: 1852.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -81.440736, lat_deg: 13.9697942, height_m: 15.2, yaw_deg: 232.5, pitch_deg: 4.2,
  fx_px: 2020.0, fy_px: 2020.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -81.4414945, lat_deg: 13.9634609, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -81.4417177, lat_deg: 13.9638313, height_m: 5.9}
