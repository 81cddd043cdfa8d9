# Generated site 0 (seed 1): basin harbour, coast facing 303 deg, 3 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-000
description: 'Generated site 0 (seed 1): basin harbour, coast facing 303 deg, 3 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 84.092566, lat_deg: -37.4610309}
land_file: gen-s1-000_land.geojson
domain: {lon_min_deg: 84.0806175, lat_min_deg: -37.4681731, lon_max_deg: 84.1045122, lat_max_deg: -37.4538874}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 285.4
    points:
    - [84.0932295, -37.4635683]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 84.091547, lat_deg: -37.4676648, height_m: 13.7, yaw_deg: 320.2, pitch_deg: 7.3,
  fx_px: 1346.0, fy_px: 1346.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 84.0919503, lat_deg: -37.4676108, height_m: 11.5, yaw_deg: 314.6, pitch_deg: 6.7,
  fx_px: 1357.4, fy_px: 1357.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 84.1004095, lat_deg: -37.4577328, height_m: 30.9, yaw_deg: 337.8, pitch_deg: 5.2,
  fx_px: 1719.5, fy_px: 1719.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 84.0904028, lat_deg: -37.4638403, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: 84.0907391, lat_deg: -37.4633586, height_m: 5.6}
