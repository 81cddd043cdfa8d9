# Generated site 185 (seed 2): open harbour, coast facing 237 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-185
description: 'Generated site 185 (seed 2): open harbour, coast facing 237 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 146.3311956, lat_deg: 41.8497215}
land_file: gen-s2-185_land.geojson
domain: {lon_min_deg: 146.3189767, lat_min_deg: 41.8412266, lon_max_deg: 146.3434177, lat_max_deg: 41.858215}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 204.1
    points:
    - [146.33311, 41.8515191]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 146.330205, lat_deg: 41.8555969, height_m: 9.1, yaw_deg: 243.4, pitch_deg: 6.7,
  fx_px: 1984.7, fy_px: 1984.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 146.3300246, lat_deg: 41.8557242, height_m: 34.1, yaw_deg: 220.2, pitch_deg: 2.7,
  fx_px: 2311.6, fy_px: 2311.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 146.3393525, lat_deg: 41.8454997, height_m: 18.2, yaw_deg: 221.7, pitch_deg: 6.7,
  fx_px: 1159.5, fy_px: 1159.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 146.3341505, lat_deg: 41.8513772, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 146.3325921, lat_deg: 41.85127, height_m: 7.6}
