# Generated site 55 (seed 1): open harbour, coast facing 53 deg, 14 camera(s) and 8 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-055
description: 'Generated site 55 (seed 1): open harbour, coast facing 53 deg, 14 camera(s) and 8 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 18.8333326, lat_deg: -6.4503411}
land_file: gen-s1-055_land.geojson
domain: {lon_min_deg: 18.824326, lat_min_deg: -6.4579971, lon_max_deg: 18.8423389, lat_max_deg: -6.442685}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 250.2
    points:
    - [18.8327114, -6.454278]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 18.8327034, lat_deg: -6.4556761, height_m: 34.8, yaw_deg: 61.6, pitch_deg: 4.7,
  fx_px: 1433.1, fy_px: 1433.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 18.8327376, lat_deg: -6.455701, height_m: 35.0, yaw_deg: 71.6, pitch_deg: 4.0,
  fx_px: 1695.0, fy_px: 1695.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 18.8324504, lat_deg: -6.4553191, height_m: 29.4, yaw_deg: 24.7, pitch_deg: 3.4,
  fx_px: 1631.6, fy_px: 1631.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 18.8322086, lat_deg: -6.4551345, height_m: 29.1, yaw_deg: 27.9, pitch_deg: 4.0,
  fx_px: 1597.8, fy_px: 1597.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 18.8324297, lat_deg: -6.4556705, height_m: 30.1, yaw_deg: 27.2, pitch_deg: 3.7,
  fx_px: 1534.0, fy_px: 1534.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 18.831672, lat_deg: -6.454628, height_m: 10.0, yaw_deg: 71.4, pitch_deg: 4.8,
  fx_px: 693.4, fy_px: 693.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 18.8316172, lat_deg: -6.4545037, height_m: 10.4, yaw_deg: 69.8, pitch_deg: 4.8,
  fx_px: 640.2, fy_px: 640.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 18.8290096, lat_deg: -6.4516833, height_m: 30.9, yaw_deg: 27.9, pitch_deg: 6.2,
  fx_px: 1558.6, fy_px: 1558.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 18.8315957, lat_deg: -6.4544866, height_m: 18.0, yaw_deg: 51.8, pitch_deg: 7.6,
  fx_px: 1382.4, fy_px: 1382.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 18.8263823, lat_deg: -6.447552, height_m: 22.3, yaw_deg: 42.8, pitch_deg: 1.5,
  fx_px: 1302.3, fy_px: 1302.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 18.8324352, lat_deg: -6.4554364, height_m: 28.8, yaw_deg: 72.7, pitch_deg: 4.1,
  fx_px: 2158.0, fy_px: 2158.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 18.8333815, lat_deg: -6.4574136, height_m: 11.1, yaw_deg: 84.6, pitch_deg: 5.0,
  fx_px: 728.3, fy_px: 728.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 18.8289233, lat_deg: -6.4514948, height_m: 11.1, yaw_deg: 21.6, pitch_deg: 4.4,
  fx_px: 2147.8, fy_px: 2147.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 18.8324014, lat_deg: -6.4553077, height_m: 13.4, yaw_deg: 85.0, pitch_deg: 2.1,
  fx_px: 1168.1, fy_px: 1168.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 18.8315886, lat_deg: -6.4544369, height_m: 7.9}
- {type: lidar, name: lidar_2, lon_deg: 18.8334163, lat_deg: -6.4537538, height_m: 4.0}
- {type: lidar, name: lidar_3, lon_deg: 18.8316686, lat_deg: -6.4545483, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: 18.8328922, lat_deg: -6.4561302, height_m: 6.8}
- {type: lidar, name: lidar_5, lon_deg: 18.8326143, lat_deg: -6.45663, height_m: 6.6}
- {type: lidar, name: lidar_6, lon_deg: 18.8324153, lat_deg: -6.4560294, height_m: 6.8}
- {type: lidar, name: lidar_7, lon_deg: 18.8325336, lat_deg: -6.4564601, height_m: 7.7}
- {type: lidar, name: lidar_8, lon_deg: 18.8332536, lat_deg: -6.4571287, height_m: 4.1}
