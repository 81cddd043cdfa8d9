# Generated site 56 (seed 1): open harbour, coast facing 38 deg, 28 camera(s) and 12 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-056
description: 'Generated site 56 (seed 1): open harbour, coast facing 38 deg, 28 camera(s) and 12 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -119.797003, lat_deg: 12.6937883}
land_file: gen-s1-056_land.geojson
domain: {lon_min_deg: -119.8073858, lat_min_deg: 12.6843288, lon_max_deg: -119.7866194, lat_max_deg: 12.7032473}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 243.6
    points:
    - [-119.8007632, 12.6929607]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -119.8007011, lat_deg: 12.6915136, height_m: 18.7, yaw_deg: 25.6, pitch_deg: 1.6,
  fx_px: 1221.0, fy_px: 1221.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -119.8007615, lat_deg: 12.6916483, height_m: 17.6, yaw_deg: 33.9, pitch_deg: 1.2,
  fx_px: 1260.1, fy_px: 1260.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -119.8053922, lat_deg: 12.6953077, height_m: 8.8, yaw_deg: 11.9, pitch_deg: 5.0,
  fx_px: 1341.2, fy_px: 1341.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -119.8055793, lat_deg: 12.694964, height_m: 9.6, yaw_deg: 12.8, pitch_deg: 4.8,
  fx_px: 1289.5, fy_px: 1289.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -119.8054063, lat_deg: 12.6948551, height_m: 10.0, yaw_deg: 11.3, pitch_deg: 4.0,
  fx_px: 1580.1, fy_px: 1580.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -119.8034864, lat_deg: 12.6936116, height_m: 9.2, yaw_deg: 8.3, pitch_deg: 3.9,
  fx_px: 1903.4, fy_px: 1903.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -119.8035564, lat_deg: 12.693765, height_m: 12.0, yaw_deg: 4.5, pitch_deg: 3.2,
  fx_px: 2038.6, fy_px: 2038.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -119.8031837, lat_deg: 12.6934164, height_m: 10.3, yaw_deg: 16.4, pitch_deg: 4.3,
  fx_px: 2263.6, fy_px: 2263.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -119.8033924, lat_deg: 12.693077, height_m: 8.0, yaw_deg: 4.6, pitch_deg: 3.1,
  fx_px: 1711.6, fy_px: 1711.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -119.8041199, lat_deg: 12.6938968, height_m: 28.8, yaw_deg: 42.7, pitch_deg: 4.9,
  fx_px: 1584.8, fy_px: 1584.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -119.8040321, lat_deg: 12.6940774, height_m: 29.5, yaw_deg: 41.7, pitch_deg: 5.1,
  fx_px: 1645.3, fy_px: 1645.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -119.8039506, lat_deg: 12.693866, height_m: 30.8, yaw_deg: 55.3, pitch_deg: 4.7,
  fx_px: 1499.4, fy_px: 1499.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -119.7971569, lat_deg: 12.6887753, height_m: 14.4, yaw_deg: 8.9, pitch_deg: 2.1,
  fx_px: 523.5, fy_px: 523.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -119.797427, lat_deg: 12.6889696, height_m: 11.9, yaw_deg: 5.1, pitch_deg: 2.5,
  fx_px: 615.8, fy_px: 615.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -119.7934166, lat_deg: 12.6857188, height_m: 12.2, yaw_deg: 46.5, pitch_deg: 3.6,
  fx_px: 614.4, fy_px: 614.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -119.8007378, lat_deg: 12.6915487, height_m: 15.3, yaw_deg: 9.9, pitch_deg: 3.4,
  fx_px: 725.6, fy_px: 725.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -119.7999691, lat_deg: 12.6907188, height_m: 8.8, yaw_deg: 16.1, pitch_deg: 2.3,
  fx_px: 456.5, fy_px: 456.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -119.8028146, lat_deg: 12.693275, height_m: 9.6, yaw_deg: 57.4, pitch_deg: 3.0,
  fx_px: 2052.0, fy_px: 2052.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -119.8006899, lat_deg: 12.6915341, height_m: 15.7, yaw_deg: 25.9, pitch_deg: 2.3,
  fx_px: 478.1, fy_px: 478.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -119.8057017, lat_deg: 12.6957061, height_m: 18.5, yaw_deg: 36.4, pitch_deg: 4.7,
  fx_px: 499.7, fy_px: 499.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -119.7999182, lat_deg: 12.6905579, height_m: 23.5, yaw_deg: 52.5, pitch_deg: 7.6,
  fx_px: 476.8, fy_px: 476.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: -119.8001469, lat_deg: 12.6908113, height_m: 27.2, yaw_deg: 70.6, pitch_deg: 6.3,
  fx_px: 573.2, fy_px: 573.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: -119.802404, lat_deg: 12.6928748, height_m: 23.5, yaw_deg: 26.1, pitch_deg: 5.3,
  fx_px: 1215.1, fy_px: 1215.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: -119.8065371, lat_deg: 12.6962425, height_m: 25.6, yaw_deg: 16.3, pitch_deg: 6.5,
  fx_px: 2463.2, fy_px: 2463.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: -119.7968433, lat_deg: 12.6885831, height_m: 34.5, yaw_deg: 5.0, pitch_deg: 3.4,
  fx_px: 698.9, fy_px: 698.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: -119.795782, lat_deg: 12.6878986, height_m: 33.9, yaw_deg: 38.1, pitch_deg: 2.7,
  fx_px: 651.1, fy_px: 651.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_27, lon_deg: -119.794226, lat_deg: 12.6863456, height_m: 16.7, yaw_deg: 72.2, pitch_deg: 4.9,
  fx_px: 487.1, fy_px: 487.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_28, lon_deg: -119.7961972, lat_deg: 12.6880722, height_m: 9.0, yaw_deg: 37.1, pitch_deg: 2.6,
  fx_px: 2586.0, fy_px: 2586.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -119.8002457, lat_deg: 12.6936034, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: -119.8017882, lat_deg: 12.6925622, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: -119.8026738, lat_deg: 12.6932491, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: -119.8032932, lat_deg: 12.6932308, height_m: 7.4}
- {type: lidar, name: lidar_5, lon_deg: -119.8016762, lat_deg: 12.6925296, height_m: 5.5}
- {type: lidar, name: lidar_6, lon_deg: -119.8007645, lat_deg: 12.6917266, height_m: 7.8}
- {type: lidar, name: lidar_7, lon_deg: -119.8013327, lat_deg: 12.6922711, height_m: 6.6}
- {type: lidar, name: lidar_8, lon_deg: -119.8018318, lat_deg: 12.6926285, height_m: 6.5}
- {type: lidar, name: lidar_9, lon_deg: -119.8043047, lat_deg: 12.6942204, height_m: 7.2}
- {type: lidar, name: lidar_10, lon_deg: -119.80452, lat_deg: 12.6940708, height_m: 7.7}
- {type: lidar, name: lidar_11, lon_deg: -119.8044229, lat_deg: 12.6941076, height_m: 7.6}
- {type: lidar, name: lidar_12, lon_deg: -119.8041531, lat_deg: 12.694106, height_m: 6.4}
