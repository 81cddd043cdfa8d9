# Generated site 116 (seed 1): open harbour, coast facing 91 deg, 6 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-116
description: 'Generated site 116 (seed 1): open harbour, coast facing 91 deg, 6 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 164.2294255, lat_deg: 58.7377263}
land_file: gen-s1-116_land.geojson
domain: {lon_min_deg: 164.2087703, lat_min_deg: 58.7304867, lon_max_deg: 164.2500893, lat_max_deg: 58.7449626}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 223.3
    points:
    - [164.2267168, 58.735236]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 164.224977, lat_deg: 58.7323519, height_m: 19.4, yaw_deg: 117.3, pitch_deg: 7.8,
  fx_px: 1356.8, fy_px: 1356.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 164.2244369, lat_deg: 58.7325506, height_m: 22.4, yaw_deg: 125.8, pitch_deg: 7.5,
  fx_px: 1368.4, fy_px: 1368.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 164.2252006, lat_deg: 58.7322762, height_m: 21.3, yaw_deg: 120.5, pitch_deg: 8.0,
  fx_px: 1557.3, fy_px: 1557.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 164.2257711, lat_deg: 58.7372531, height_m: 29.0, yaw_deg: 88.3, pitch_deg: 4.3,
  fx_px: 1196.2, fy_px: 1196.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 164.2264504, lat_deg: 58.7408263, height_m: 27.0, yaw_deg: 118.7, pitch_deg: 5.4,
  fx_px: 2266.3, fy_px: 2266.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 164.2252796, lat_deg: 58.7356037, height_m: 19.4, yaw_deg: 74.6, pitch_deg: 8.0,
  fx_px: 2064.4, fy_px: 2064.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 164.2253018, lat_deg: 58.7357907, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 164.2251994, lat_deg: 58.7357847, height_m: 4.5}
- {type: lidar, name: lidar_3, lon_deg: 164.2279298, lat_deg: 58.7352224, height_m: 5.9}
