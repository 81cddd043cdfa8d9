# Generated site 14 (seed 1): open harbour, coast facing 151 deg, 16 camera(s) and 10 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-014
description: 'Generated site 14 (seed 1): open harbour, coast facing 151 deg, 16 camera(s) and 10 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 96.4812463, lat_deg: 0.6628858}
land_file: gen-s1-014_land.geojson
domain: {lon_min_deg: 96.4702386, lat_min_deg: 0.6542552, lon_max_deg: 96.4922542, lat_max_deg: 0.6715164}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 263.9
    points:
    - [96.4775559, 0.6621585]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 96.4785455, lat_deg: 0.6641014, height_m: 27.3, yaw_deg: 159.7, pitch_deg: 3.6,
  fx_px: 1255.9, fy_px: 1255.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 96.4784953, lat_deg: 0.6640318, height_m: 25.9, yaw_deg: 161.2, pitch_deg: 4.4,
  fx_px: 1153.5, fy_px: 1153.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 96.4750496, lat_deg: 0.6622086, height_m: 17.0, yaw_deg: 142.8, pitch_deg: 4.6,
  fx_px: 464.8, fy_px: 464.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 96.4750635, lat_deg: 0.6625902, height_m: 19.2, yaw_deg: 131.8, pitch_deg: 5.2,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 96.4752024, lat_deg: 0.6625116, height_m: 17.5, yaw_deg: 157.8, pitch_deg: 5.5,
  fx_px: 484.7, fy_px: 484.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 96.479198, lat_deg: 0.6643915, height_m: 30.6, yaw_deg: 139.2, pitch_deg: 1.4,
  fx_px: 1476.8, fy_px: 1476.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 96.4792447, lat_deg: 0.6644678, height_m: 29.2, yaw_deg: 134.2, pitch_deg: 2.0,
  fx_px: 1402.1, fy_px: 1402.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 96.476309, lat_deg: 0.6626132, height_m: 26.1, yaw_deg: 140.4, pitch_deg: 6.8,
  fx_px: 617.5, fy_px: 617.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 96.4833725, lat_deg: 0.6670354, height_m: 15.1, yaw_deg: 142.2, pitch_deg: 4.0,
  fx_px: 466.7, fy_px: 466.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 96.4834654, lat_deg: 0.6671976, height_m: 25.6, yaw_deg: 173.3, pitch_deg: 7.7,
  fx_px: 2259.1, fy_px: 2259.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 96.4763325, lat_deg: 0.6625947, height_m: 23.8, yaw_deg: 132.2, pitch_deg: 2.0,
  fx_px: 599.4, fy_px: 599.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 96.4765894, lat_deg: 0.662959, height_m: 26.6, yaw_deg: 154.6, pitch_deg: 6.1,
  fx_px: 624.9, fy_px: 624.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 96.4757374, lat_deg: 0.6622837, height_m: 17.8, yaw_deg: 147.2, pitch_deg: 4.2,
  fx_px: 1867.8, fy_px: 1867.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 96.4805893, lat_deg: 0.6651939, height_m: 26.5, yaw_deg: 158.6, pitch_deg: 6.8,
  fx_px: 2520.7, fy_px: 2520.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 96.4846898, lat_deg: 0.6680143, height_m: 12.6, yaw_deg: 154.2, pitch_deg: 3.7,
  fx_px: 1176.9, fy_px: 1176.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 96.4815003, lat_deg: 0.6661603, height_m: 16.3, yaw_deg: 121.3, pitch_deg: 2.8,
  fx_px: 609.6, fy_px: 609.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 96.4774799, lat_deg: 0.6634009, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: 96.4780443, lat_deg: 0.6612847, height_m: 7.6}
- {type: lidar, name: lidar_3, lon_deg: 96.4753986, lat_deg: 0.6622114, height_m: 4.7}
- {type: lidar, name: lidar_4, lon_deg: 96.4757747, lat_deg: 0.6623765, height_m: 4.0}
- {type: lidar, name: lidar_5, lon_deg: 96.4757399, lat_deg: 0.6623078, height_m: 4.9}
- {type: lidar, name: lidar_6, lon_deg: 96.4753357, lat_deg: 0.6624744, height_m: 5.4}
- {type: lidar, name: lidar_7, lon_deg: 96.4788754, lat_deg: 0.6640956, height_m: 5.8}
- {type: lidar, name: lidar_8, lon_deg: 96.4769785, lat_deg: 0.6630956, height_m: 4.0}
- {type: lidar, name: lidar_9, lon_deg: 96.4785666, lat_deg: 0.6640527, height_m: 5.3}
- {type: lidar, name: lidar_10, lon_deg: 96.4767896, lat_deg: 0.6630084, height_m: 4.2}
