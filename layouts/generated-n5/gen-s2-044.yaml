# Generated site 44 (seed 2): basin harbour, coast facing 311 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-044
description: 'Generated site 44 (seed 2): basin harbour, coast facing 311 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -34.9029645, lat_deg: -57.1782885}
land_file: gen-s2-044_land.geojson
domain: {lon_min_deg: -34.9232801, lat_min_deg: -57.186963, lon_max_deg: -34.8826585, lat_max_deg: -57.1696106}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 324.0
    points:
    - [-34.905802, -57.1811481]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -34.894493, lat_deg: -57.175667, height_m: 30.4, yaw_deg: 282.5, pitch_deg: 2.8,
  fx_px: 1590.9, fy_px: 1590.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -34.8980017, lat_deg: -57.1784283, height_m: 14.3, yaw_deg: 291.3, pitch_deg: 4.9,
  fx_px: 597.7, fy_px: 597.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -34.8927571, lat_deg: -57.1745921, height_m: 9.8, yaw_deg: 297.9, pitch_deg: 7.6,
  fx_px: 2399.1, fy_px: 2399.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -34.9105261, lat_deg: -57.1814265, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -34.9099479, lat_deg: -57.181004, height_m: 6.5}
