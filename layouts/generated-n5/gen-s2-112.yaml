# Generated site 112 (seed 2): open harbour, coast facing 344 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-112
description: 'Generated site 112 (seed 2): open harbour, coast facing 344 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -21.3203391, lat_deg: 37.8524605}
land_file: gen-s2-112_land.geojson
domain: {lon_min_deg: -21.3313644, lat_min_deg: 37.8449777, lon_max_deg: -21.3093116, lat_max_deg: 37.8599422}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 258.6
    points:
    - [-21.3237009, 37.8511297]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -21.3145208, lat_deg: 37.8514632, height_m: 28.8, yaw_deg: 352.7, pitch_deg: 6.5,
  fx_px: 1288.4, fy_px: 1288.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -21.3154984, lat_deg: 37.85109, height_m: 15.2, yaw_deg: 316.0, pitch_deg: 1.6,
  fx_px: 733.9, fy_px: 733.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -21.3180833, lat_deg: 37.8510596, height_m: 9.9, yaw_deg: 355.3, pitch_deg: 6.8,
  fx_px: 1495.7, fy_px: 1495.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -21.3204921, lat_deg: 37.8503353, height_m: 6.1}
- {type: lidar, name: lidar_2, lon_deg: -21.324039, lat_deg: 37.8520428, height_m: 6.1}
