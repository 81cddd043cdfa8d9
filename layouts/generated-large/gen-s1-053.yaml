# Generated site 53 (seed 1): open harbour, coast facing 152 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-053
description: 'Generated site 53 (seed 1): open harbour, coast facing 152 deg, 8 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 176.3499989, lat_deg: 15.8400679}
land_file: gen-s1-053_land.geojson
domain: {lon_min_deg: 176.3385745, lat_min_deg: 15.8303307, lon_max_deg: 176.3614244, lat_max_deg: 15.8498045}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.6
    points:
    - [176.3475571, 15.8440583]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 176.3465845, lat_deg: 15.8446122, height_m: 30.3, yaw_deg: 169.3, pitch_deg: 7.2,
  fx_px: 2560.6, fy_px: 2560.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 176.3468245, lat_deg: 15.8450537, height_m: 32.1, yaw_deg: 156.0, pitch_deg: 6.5,
  fx_px: 2374.6, fy_px: 2374.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 176.3463025, lat_deg: 15.8444204, height_m: 32.2, yaw_deg: 171.5, pitch_deg: 6.3,
  fx_px: 2435.6, fy_px: 2435.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 176.3464881, lat_deg: 15.8446786, height_m: 13.5, yaw_deg: 175.0, pitch_deg: 6.9,
  fx_px: 487.1, fy_px: 487.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 176.3430058, lat_deg: 15.8423781, height_m: 29.6, yaw_deg: 165.1, pitch_deg: 6.2,
  fx_px: 2173.5, fy_px: 2173.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 176.3528325, lat_deg: 15.8466564, height_m: 12.3, yaw_deg: 128.2, pitch_deg: 4.8,
  fx_px: 1351.0, fy_px: 1351.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 176.3402167, lat_deg: 15.8404348, height_m: 17.2, yaw_deg: 128.2, pitch_deg: 3.2,
  fx_px: 455.0, fy_px: 455.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 176.3425537, lat_deg: 15.8421696, height_m: 20.8, yaw_deg: 185.5, pitch_deg: 2.6,
  fx_px: 538.6, fy_px: 538.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 176.3477228, lat_deg: 15.8449159, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 176.347623, lat_deg: 15.8445695, height_m: 4.5}
- {type: lidar, name: lidar_3, lon_deg: 176.34783, lat_deg: 15.8435577, height_m: 7.5}
