# Generated site 177 (seed 2): estuary harbour, coast facing 211 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-177
description: 'Generated site 177 (seed 2): estuary harbour, coast facing 211 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 11.079375, lat_deg: 17.3941498}
land_file: gen-s2-177_land.geojson
domain: {lon_min_deg: 11.0702785, lat_min_deg: 17.387062, lon_max_deg: 11.0884722, lat_max_deg: 17.4012373}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 195.0
    points:
    - [11.0797258, 17.3948656]
    - [11.0996518, 17.4270038]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 11.0774296, lat_deg: 17.3994309, height_m: 27.6, yaw_deg: 211.8, pitch_deg: 2.9,
  fx_px: 488.2, fy_px: 488.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 11.0763683, lat_deg: 17.3998806, height_m: 24.2, yaw_deg: 212.7, pitch_deg: 7.1,
  fx_px: 1176.3, fy_px: 1176.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 11.0784326, lat_deg: 17.3988286, height_m: 19.1, yaw_deg: 218.6, pitch_deg: 5.4,
  fx_px: 1763.4, fy_px: 1763.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 11.078851, lat_deg: 17.3956074, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: 11.0807092, lat_deg: 17.3987485, height_m: 6.3}
