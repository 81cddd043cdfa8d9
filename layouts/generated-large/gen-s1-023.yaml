# Generated site 23 (seed 1): basin harbour, coast facing 175 deg, 22 camera(s) and 10 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-023
description: 'Generated site 23 (seed 1): basin harbour, coast facing 175 deg, 22 camera(s) and 10 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 83.5403536, lat_deg: 3.6038847}
land_file: gen-s1-023_land.geojson
domain: {lon_min_deg: 83.532186, lat_min_deg: 3.5964476, lon_max_deg: 83.5485213, lat_max_deg: 3.6113218}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 261.1
    points:
    - [83.538333, 3.6031275]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 83.5418356, lat_deg: 3.605182, height_m: 15.0, yaw_deg: 157.4, pitch_deg: 4.1,
  fx_px: 688.2, fy_px: 688.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 83.5416933, lat_deg: 3.6053014, height_m: 17.5, yaw_deg: 140.2, pitch_deg: 3.5,
  fx_px: 1203.2, fy_px: 1203.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 83.5415599, lat_deg: 3.6051483, height_m: 15.6, yaw_deg: 140.8, pitch_deg: 3.8,
  fx_px: 656.3, fy_px: 656.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 83.5418792, lat_deg: 3.6051725, height_m: 14.0, yaw_deg: 173.6, pitch_deg: 4.1,
  fx_px: 636.5, fy_px: 636.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 83.5365488, lat_deg: 3.6048641, height_m: 32.4, yaw_deg: 165.2, pitch_deg: 1.3,
  fx_px: 543.5, fy_px: 543.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 83.5363518, lat_deg: 3.6051199, height_m: 33.8, yaw_deg: 169.1, pitch_deg: 1.0,
  fx_px: 489.3, fy_px: 489.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 83.5362409, lat_deg: 3.605047, height_m: 32.3, yaw_deg: 149.1, pitch_deg: 2.0,
  fx_px: 526.4, fy_px: 526.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 83.5441805, lat_deg: 3.6053869, height_m: 19.8, yaw_deg: 187.9, pitch_deg: 4.4,
  fx_px: 1713.1, fy_px: 1713.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 83.5436907, lat_deg: 3.6055368, height_m: 20.8, yaw_deg: 178.2, pitch_deg: 4.3,
  fx_px: 1462.1, fy_px: 1462.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 83.5440591, lat_deg: 3.6054958, height_m: 19.4, yaw_deg: 182.9, pitch_deg: 5.3,
  fx_px: 1460.1, fy_px: 1460.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 83.5442429, lat_deg: 3.6052691, height_m: 17.0, yaw_deg: 194.0, pitch_deg: 3.4,
  fx_px: 1447.8, fy_px: 1447.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 83.5382488, lat_deg: 3.6044853, height_m: 28.1, yaw_deg: 207.6, pitch_deg: 6.0,
  fx_px: 540.0, fy_px: 540.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 83.5348043, lat_deg: 3.60431, height_m: 29.0, yaw_deg: 174.7, pitch_deg: 7.0,
  fx_px: 556.3, fy_px: 556.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 83.5364774, lat_deg: 3.6048465, height_m: 16.3, yaw_deg: 167.1, pitch_deg: 3.7,
  fx_px: 624.4, fy_px: 624.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 83.5376431, lat_deg: 3.6046735, height_m: 15.9, yaw_deg: 182.6, pitch_deg: 4.4,
  fx_px: 465.5, fy_px: 465.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 83.5451641, lat_deg: 3.6051247, height_m: 24.7, yaw_deg: 141.1, pitch_deg: 5.4,
  fx_px: 2507.8, fy_px: 2507.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 83.5377369, lat_deg: 3.6046737, height_m: 17.9, yaw_deg: 175.7, pitch_deg: 3.4,
  fx_px: 1181.9, fy_px: 1181.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 83.5445013, lat_deg: 3.6053282, height_m: 14.8, yaw_deg: 148.1, pitch_deg: 4.8,
  fx_px: 1967.8, fy_px: 1967.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 83.5354186, lat_deg: 3.6046536, height_m: 21.5, yaw_deg: 193.1, pitch_deg: 4.8,
  fx_px: 1827.3, fy_px: 1827.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 83.5408015, lat_deg: 3.6050434, height_m: 32.4, yaw_deg: 150.9, pitch_deg: 6.0,
  fx_px: 1459.2, fy_px: 1459.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 83.5387002, lat_deg: 3.6045549, height_m: 15.1, yaw_deg: 166.7, pitch_deg: 2.2,
  fx_px: 2109.7, fy_px: 2109.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 83.5374361, lat_deg: 3.6046942, height_m: 34.5, yaw_deg: 147.4, pitch_deg: 5.1,
  fx_px: 752.6, fy_px: 752.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 83.5392382, lat_deg: 3.6015355, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: 83.5397354, lat_deg: 3.6016177, height_m: 4.6}
- {type: lidar, name: lidar_3, lon_deg: 83.5353331, lat_deg: 3.6045324, height_m: 6.0}
- {type: lidar, name: lidar_4, lon_deg: 83.5351359, lat_deg: 3.604673, height_m: 5.1}
- {type: lidar, name: lidar_5, lon_deg: 83.5350636, lat_deg: 3.6044556, height_m: 7.8}
- {type: lidar, name: lidar_6, lon_deg: 83.54124, lat_deg: 3.6050489, height_m: 4.8}
- {type: lidar, name: lidar_7, lon_deg: 83.535917, lat_deg: 3.6047278, height_m: 5.4}
- {type: lidar, name: lidar_8, lon_deg: 83.5363265, lat_deg: 3.6047633, height_m: 4.4}
- {type: lidar, name: lidar_9, lon_deg: 83.5364798, lat_deg: 3.6049828, height_m: 4.5}
- {type: lidar, name: lidar_10, lon_deg: 83.5362319, lat_deg: 3.6050891, height_m: 5.0}
