# Generated site 62 (seed 1): basin harbour, coast facing 67 deg, 13 camera(s) and 4 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-062
description: 'Generated site 62 (seed 1): basin harbour, coast facing 67 deg, 13 camera(s) and 4 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 65.5181145, lat_deg: -20.8820165}
land_file: gen-s1-062_land.geojson
domain: {lon_min_deg: 65.505636, lat_min_deg: -20.8896105, lon_max_deg: 65.5305918, lat_max_deg: -20.8744215}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 274.4
    points:
    - [65.5147821, -20.8846222]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 65.5116542, lat_deg: -20.8818015, height_m: 22.9, yaw_deg: 62.4, pitch_deg: 3.4,
  fx_px: 1842.2, fy_px: 1842.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 65.5112637, lat_deg: -20.8814566, height_m: 21.5, yaw_deg: 47.9, pitch_deg: 3.5,
  fx_px: 2295.5, fy_px: 2295.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 65.5116562, lat_deg: -20.881843, height_m: 23.7, yaw_deg: 54.1, pitch_deg: 3.2,
  fx_px: 2108.4, fy_px: 2108.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 65.5104048, lat_deg: -20.8784039, height_m: 22.6, yaw_deg: 46.6, pitch_deg: 6.3,
  fx_px: 475.7, fy_px: 475.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 65.5099676, lat_deg: -20.878694, height_m: 22.9, yaw_deg: 32.6, pitch_deg: 6.2,
  fx_px: 504.4, fy_px: 504.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 65.5148451, lat_deg: -20.888531, height_m: 20.5, yaw_deg: 32.4, pitch_deg: 7.2,
  fx_px: 1602.9, fy_px: 1602.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 65.5126649, lat_deg: -20.8835677, height_m: 31.6, yaw_deg: 62.6, pitch_deg: 6.5,
  fx_px: 1180.5, fy_px: 1180.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 65.5132412, lat_deg: -20.8852559, height_m: 29.9, yaw_deg: 32.5, pitch_deg: 7.5,
  fx_px: 1454.3, fy_px: 1454.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 65.5106979, lat_deg: -20.8807569, height_m: 31.5, yaw_deg: 62.5, pitch_deg: 3.4,
  fx_px: 1615.3, fy_px: 1615.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 65.5129579, lat_deg: -20.8846562, height_m: 33.8, yaw_deg: 36.9, pitch_deg: 7.0,
  fx_px: 724.7, fy_px: 724.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 65.5146226, lat_deg: -20.8877258, height_m: 21.5, yaw_deg: 89.1, pitch_deg: 3.1,
  fx_px: 709.8, fy_px: 709.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 65.5148808, lat_deg: -20.8889577, height_m: 25.2, yaw_deg: 41.7, pitch_deg: 2.5,
  fx_px: 2420.0, fy_px: 2420.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 65.5107368, lat_deg: -20.8805721, height_m: 32.1, yaw_deg: 35.5, pitch_deg: 4.8,
  fx_px: 703.6, fy_px: 703.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 65.516331, lat_deg: -20.8832556, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 65.5160773, lat_deg: -20.8827897, height_m: 7.1}
- {type: lidar, name: lidar_3, lon_deg: 65.5141, lat_deg: -20.8862081, height_m: 4.5}
- {type: lidar, name: lidar_4, lon_deg: 65.5138052, lat_deg: -20.886336, height_m: 4.9}
