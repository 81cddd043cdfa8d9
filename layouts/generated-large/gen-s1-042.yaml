# Generated site 42 (seed 1): open harbour, coast facing 46 deg, 27 camera(s) and 12 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-042
description: 'Generated site 42 (seed 1): open harbour, coast facing 46 deg, 27 camera(s) and 12 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -179.6438771, lat_deg: 27.8152788}
land_file: gen-s1-042_land.geojson
domain: {lon_min_deg: -179.6533301, lat_min_deg: 27.8077217, lon_max_deg: -179.6344229, lat_max_deg: 27.8228352}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 253.0
    points:
    - [-179.6465635, 27.8157791]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -179.639459, lat_deg: 27.8084834, height_m: 26.0, yaw_deg: 11.4, pitch_deg: 6.5,
  fx_px: 528.0, fy_px: 528.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -179.6394018, lat_deg: 27.8086774, height_m: 25.3, yaw_deg: 15.3, pitch_deg: 6.5,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -179.6394107, lat_deg: 27.8086107, height_m: 23.5, yaw_deg: 23.4, pitch_deg: 6.0,
  fx_px: 477.0, fy_px: 477.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -179.6394618, lat_deg: 27.8084552, height_m: 24.1, yaw_deg: 21.3, pitch_deg: 5.6,
  fx_px: 624.3, fy_px: 624.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -179.6471969, lat_deg: 27.8146845, height_m: 10.0, yaw_deg: 62.3, pitch_deg: 1.1,
  fx_px: 635.8, fy_px: 635.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -179.647072, lat_deg: 27.8144108, height_m: 8.0, yaw_deg: 74.1, pitch_deg: 1.6,
  fx_px: 721.3, fy_px: 721.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -179.6473534, lat_deg: 27.8147804, height_m: 8.1, yaw_deg: 65.9, pitch_deg: 2.0,
  fx_px: 721.7, fy_px: 721.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -179.6497541, lat_deg: 27.817157, height_m: 9.5, yaw_deg: 15.4, pitch_deg: 2.3,
  fx_px: 1610.2, fy_px: 1610.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -179.6502634, lat_deg: 27.8171016, height_m: 8.0, yaw_deg: 12.7, pitch_deg: 2.8,
  fx_px: 1910.4, fy_px: 1910.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -179.6500479, lat_deg: 27.8172299, height_m: 9.5, yaw_deg: 15.1, pitch_deg: 2.9,
  fx_px: 1772.1, fy_px: 1772.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -179.6500916, lat_deg: 27.8168261, height_m: 11.9, yaw_deg: 23.1, pitch_deg: 3.3,
  fx_px: 1769.5, fy_px: 1769.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -179.6476043, lat_deg: 27.8152372, height_m: 32.2, yaw_deg: 54.9, pitch_deg: 7.1,
  fx_px: 1528.6, fy_px: 1528.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -179.6477152, lat_deg: 27.8154081, height_m: 34.1, yaw_deg: 46.8, pitch_deg: 7.2,
  fx_px: 1369.7, fy_px: 1369.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -179.647504, lat_deg: 27.8151714, height_m: 30.0, yaw_deg: 52.8, pitch_deg: 7.4,
  fx_px: 1452.6, fy_px: 1452.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -179.6506589, lat_deg: 27.8183279, height_m: 31.1, yaw_deg: 22.9, pitch_deg: 3.1,
  fx_px: 1480.3, fy_px: 1480.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -179.6452513, lat_deg: 27.8133106, height_m: 17.9, yaw_deg: 40.1, pitch_deg: 7.9,
  fx_px: 758.4, fy_px: 758.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -179.6459371, lat_deg: 27.8136885, height_m: 23.1, yaw_deg: 38.7, pitch_deg: 5.3,
  fx_px: 498.3, fy_px: 498.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -179.6454182, lat_deg: 27.8134427, height_m: 24.5, yaw_deg: 22.4, pitch_deg: 6.5,
  fx_px: 474.1, fy_px: 474.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -179.6454671, lat_deg: 27.8134596, height_m: 26.8, yaw_deg: 51.0, pitch_deg: 6.7,
  fx_px: 1291.5, fy_px: 1291.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -179.6423712, lat_deg: 27.8110481, height_m: 32.7, yaw_deg: 18.4, pitch_deg: 6.1,
  fx_px: 642.2, fy_px: 642.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -179.6408012, lat_deg: 27.8099955, height_m: 26.4, yaw_deg: 79.2, pitch_deg: 7.9,
  fx_px: 703.9, fy_px: 703.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -179.6400769, lat_deg: 27.8094996, height_m: 11.0, yaw_deg: 60.2, pitch_deg: 5.5,
  fx_px: 604.9, fy_px: 604.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -179.6486801, lat_deg: 27.8161726, height_m: 17.7, yaw_deg: 51.4, pitch_deg: 2.8,
  fx_px: 1401.2, fy_px: 1401.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -179.6507721, lat_deg: 27.8185242, height_m: 29.7, yaw_deg: 16.8, pitch_deg: 7.9,
  fx_px: 2628.2, fy_px: 2628.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -179.6394602, lat_deg: 27.8085346, height_m: 13.9, yaw_deg: 33.3, pitch_deg: 2.6,
  fx_px: 712.4, fy_px: 712.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: -179.6392361, lat_deg: 27.8082673, height_m: 14.4, yaw_deg: 15.6, pitch_deg: 7.1,
  fx_px: 742.8, fy_px: 742.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_27, lon_deg: -179.6459745, lat_deg: 27.8136437, height_m: 21.6, yaw_deg: 39.5, pitch_deg: 6.1,
  fx_px: 517.5, fy_px: 517.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -179.6478097, lat_deg: 27.8154555, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: -179.647645, lat_deg: 27.8154197, height_m: 4.0}
- {type: lidar, name: lidar_3, lon_deg: -179.6479675, lat_deg: 27.8157518, height_m: 5.1}
- {type: lidar, name: lidar_4, lon_deg: -179.6458368, lat_deg: 27.8164086, height_m: 7.3}
- {type: lidar, name: lidar_5, lon_deg: -179.6498003, lat_deg: 27.8173625, height_m: 4.9}
- {type: lidar, name: lidar_6, lon_deg: -179.6477344, lat_deg: 27.815536, height_m: 6.1}
- {type: lidar, name: lidar_7, lon_deg: -179.6475561, lat_deg: 27.8153457, height_m: 7.2}
- {type: lidar, name: lidar_8, lon_deg: -179.6473261, lat_deg: 27.8149801, height_m: 7.0}
- {type: lidar, name: lidar_9, lon_deg: -179.6480222, lat_deg: 27.8158189, height_m: 7.8}
- {type: lidar, name: lidar_10, lon_deg: -179.6482546, lat_deg: 27.8155207, height_m: 8.0}
- {type: lidar, name: lidar_11, lon_deg: -179.6480991, lat_deg: 27.8158244, height_m: 7.5}
- {type: lidar, name: lidar_12, lon_deg: -179.6470217, lat_deg: 27.8146239, height_m: 4.4}
