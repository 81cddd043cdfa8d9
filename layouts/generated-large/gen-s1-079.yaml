# Generated site 79 (seed 1): basin harbour, coast facing 189 deg, 17 camera(s) and 7 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-079
description: 'Generated site 79 (seed 1): basin harbour, coast facing 189 deg, 17 camera(s) and 7 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -11.6569259, lat_deg: -15.0814569}
land_file: gen-s1-079_land.geojson
domain: {lon_min_deg: -11.6668771, lat_min_deg: -15.0910317, lon_max_deg: -11.6469755, lat_max_deg: -15.0718817}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 297.0
    points:
    - [-11.6613764, -15.080388]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -11.659089, lat_deg: -15.0798319, height_m: 16.5, yaw_deg: 215.7, pitch_deg: 2.2,
  fx_px: 576.3, fy_px: 576.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -11.6597387, lat_deg: -15.0796145, height_m: 18.8, yaw_deg: 219.6, pitch_deg: 1.9,
  fx_px: 645.2, fy_px: 645.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -11.6591119, lat_deg: -15.0796799, height_m: 19.2, yaw_deg: 210.7, pitch_deg: 3.2,
  fx_px: 624.2, fy_px: 624.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -11.6590681, lat_deg: -15.0798671, height_m: 18.2, yaw_deg: 216.9, pitch_deg: 2.0,
  fx_px: 630.3, fy_px: 630.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -11.6598787, lat_deg: -15.0794748, height_m: 34.3, yaw_deg: 219.9, pitch_deg: 3.6,
  fx_px: 562.9, fy_px: 562.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -11.6601342, lat_deg: -15.0794498, height_m: 32.3, yaw_deg: 221.9, pitch_deg: 2.6,
  fx_px: 666.3, fy_px: 666.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -11.6599171, lat_deg: -15.0793422, height_m: 32.3, yaw_deg: 211.8, pitch_deg: 4.2,
  fx_px: 655.4, fy_px: 655.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -11.6505289, lat_deg: -15.0810591, height_m: 12.4, yaw_deg: 176.3, pitch_deg: 3.3,
  fx_px: 1444.9, fy_px: 1444.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -11.6538238, lat_deg: -15.080678, height_m: 11.2, yaw_deg: 216.1, pitch_deg: 4.1,
  fx_px: 485.8, fy_px: 485.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -11.660412, lat_deg: -15.0794074, height_m: 25.6, yaw_deg: 217.1, pitch_deg: 4.0,
  fx_px: 1491.7, fy_px: 1491.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -11.6560817, lat_deg: -15.0803908, height_m: 32.6, yaw_deg: 209.1, pitch_deg: 6.0,
  fx_px: 573.0, fy_px: 573.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -11.6535397, lat_deg: -15.0807159, height_m: 12.6, yaw_deg: 212.3, pitch_deg: 4.6,
  fx_px: 660.8, fy_px: 660.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -11.6493802, lat_deg: -15.0811667, height_m: 26.3, yaw_deg: 185.6, pitch_deg: 3.9,
  fx_px: 549.6, fy_px: 549.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -11.6523721, lat_deg: -15.0809378, height_m: 33.8, yaw_deg: 215.2, pitch_deg: 4.3,
  fx_px: 674.9, fy_px: 674.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -11.6501546, lat_deg: -15.0810514, height_m: 31.3, yaw_deg: 210.2, pitch_deg: 4.7,
  fx_px: 517.2, fy_px: 517.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -11.6527209, lat_deg: -15.0809049, height_m: 17.5, yaw_deg: 183.9, pitch_deg: 5.1,
  fx_px: 1451.7, fy_px: 1451.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -11.6553828, lat_deg: -15.080671, height_m: 30.7, yaw_deg: 205.3, pitch_deg: 7.7,
  fx_px: 690.2, fy_px: 690.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -11.6596167, lat_deg: -15.0819302, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: -11.6595975, lat_deg: -15.0817918, height_m: 6.1}
- {type: lidar, name: lidar_3, lon_deg: -11.6596161, lat_deg: -15.0819627, height_m: 7.8}
- {type: lidar, name: lidar_4, lon_deg: -11.6603962, lat_deg: -15.0818494, height_m: 6.0}
- {type: lidar, name: lidar_5, lon_deg: -11.6615099, lat_deg: -15.0794291, height_m: 4.2}
- {type: lidar, name: lidar_6, lon_deg: -11.6596383, lat_deg: -15.0796827, height_m: 6.7}
- {type: lidar, name: lidar_7, lon_deg: -11.6637534, lat_deg: -15.0792609, height_m: 5.7}
