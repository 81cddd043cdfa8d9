# Generated site 67 (seed 1): open harbour, coast facing 207 deg, 19 camera(s) and 6 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-067
description: 'Generated site 67 (seed 1): open harbour, coast facing 207 deg, 19 camera(s) and 6 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 39.670959, lat_deg: 4.870369}
land_file: gen-s1-067_land.geojson
domain: {lon_min_deg: 39.6617391, lat_min_deg: 4.8608109, lon_max_deg: 39.6801791, lat_max_deg: 4.8799269}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 214.6
    points:
    - [39.6743568, 4.8693787]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 39.6700521, lat_deg: 4.8726179, height_m: 25.0, yaw_deg: 200.6, pitch_deg: 5.0,
  fx_px: 1364.4, fy_px: 1364.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 39.6699986, lat_deg: 4.8726179, height_m: 26.7, yaw_deg: 190.8, pitch_deg: 4.6,
  fx_px: 1527.6, fy_px: 1527.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 39.6699714, lat_deg: 4.8728414, height_m: 25.4, yaw_deg: 216.3, pitch_deg: 4.4,
  fx_px: 1175.8, fy_px: 1175.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 39.6786214, lat_deg: 4.8687758, height_m: 19.9, yaw_deg: 235.2, pitch_deg: 7.3,
  fx_px: 2609.8, fy_px: 2609.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 39.6789132, lat_deg: 4.8687099, height_m: 22.0, yaw_deg: 234.1, pitch_deg: 8.0,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 39.6783843, lat_deg: 4.868968, height_m: 18.5, yaw_deg: 233.6, pitch_deg: 8.0,
  fx_px: 2183.9, fy_px: 2183.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 39.6783447, lat_deg: 4.8687106, height_m: 21.3, yaw_deg: 242.0, pitch_deg: 7.5,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 39.6745225, lat_deg: 4.870133, height_m: 15.7, yaw_deg: 205.1, pitch_deg: 4.3,
  fx_px: 1720.0, fy_px: 1720.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 39.6743389, lat_deg: 4.870368, height_m: 18.2, yaw_deg: 228.7, pitch_deg: 4.5,
  fx_px: 1571.3, fy_px: 1571.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 39.6778158, lat_deg: 4.8688207, height_m: 22.2, yaw_deg: 231.1, pitch_deg: 5.0,
  fx_px: 1429.3, fy_px: 1429.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 39.6701344, lat_deg: 4.8727186, height_m: 22.2, yaw_deg: 193.8, pitch_deg: 7.1,
  fx_px: 2129.1, fy_px: 2129.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 39.677749, lat_deg: 4.8687527, height_m: 11.6, yaw_deg: 173.1, pitch_deg: 3.2,
  fx_px: 2529.3, fy_px: 2529.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 39.6760768, lat_deg: 4.8692111, height_m: 30.5, yaw_deg: 240.8, pitch_deg: 3.3,
  fx_px: 509.4, fy_px: 509.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 39.6662905, lat_deg: 4.875132, height_m: 31.4, yaw_deg: 216.6, pitch_deg: 7.7,
  fx_px: 527.6, fy_px: 527.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 39.675268, lat_deg: 4.8698446, height_m: 15.8, yaw_deg: 233.4, pitch_deg: 2.5,
  fx_px: 626.9, fy_px: 626.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 39.67138, lat_deg: 4.8719367, height_m: 29.7, yaw_deg: 211.9, pitch_deg: 6.3,
  fx_px: 1276.9, fy_px: 1276.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 39.676139, lat_deg: 4.8690907, height_m: 30.6, yaw_deg: 240.2, pitch_deg: 6.2,
  fx_px: 1409.7, fy_px: 1409.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 39.6665704, lat_deg: 4.8749288, height_m: 20.2, yaw_deg: 177.3, pitch_deg: 6.3,
  fx_px: 1634.0, fy_px: 1634.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 39.6689213, lat_deg: 4.8732096, height_m: 13.8, yaw_deg: 204.5, pitch_deg: 4.6,
  fx_px: 1866.2, fy_px: 1866.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 39.6751445, lat_deg: 4.8697332, height_m: 4.5}
- {type: lidar, name: lidar_2, lon_deg: 39.6741042, lat_deg: 4.8688823, height_m: 5.8}
- {type: lidar, name: lidar_3, lon_deg: 39.6766792, lat_deg: 4.8690363, height_m: 4.9}
- {type: lidar, name: lidar_4, lon_deg: 39.6767557, lat_deg: 4.8690628, height_m: 4.7}
- {type: lidar, name: lidar_5, lon_deg: 39.6767042, lat_deg: 4.8690474, height_m: 5.7}
- {type: lidar, name: lidar_6, lon_deg: 39.677889, lat_deg: 4.8686687, height_m: 4.1}
