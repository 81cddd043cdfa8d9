# Generated site 36 (seed 1): basin harbour, coast facing 32 deg, 19 camera(s) and 7 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-036
description: 'Generated site 36 (seed 1): basin harbour, coast facing 32 deg, 19 camera(s) and 7 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -29.7389559, lat_deg: -35.439111}
land_file: gen-s1-036_land.geojson
domain: {lon_min_deg: -29.7527406, lat_min_deg: -35.4465119, lon_max_deg: -29.7251738, lat_max_deg: -35.4317086}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 293.1
    points:
    - [-29.736658, -35.4422973]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -29.741094, lat_deg: -35.4413252, height_m: 8.3, yaw_deg: 15.8, pitch_deg: 2.3,
  fx_px: 2205.7, fy_px: 2205.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -29.7412136, lat_deg: -35.4412219, height_m: 9.5, yaw_deg: 9.8, pitch_deg: 2.3,
  fx_px: 2177.8, fy_px: 2177.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -29.7445517, lat_deg: -35.439633, height_m: 8.5, yaw_deg: 57.8, pitch_deg: 7.3,
  fx_px: 1204.8, fy_px: 1204.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -29.744679, lat_deg: -35.4397703, height_m: 10.8, yaw_deg: 56.7, pitch_deg: 6.6,
  fx_px: 1418.8, fy_px: 1418.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -29.7448362, lat_deg: -35.4397918, height_m: 11.4, yaw_deg: 47.7, pitch_deg: 8.0,
  fx_px: 747.4, fy_px: 747.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -29.745048, lat_deg: -35.4395992, height_m: 8.0, yaw_deg: 51.0, pitch_deg: 6.6,
  fx_px: 1275.9, fy_px: 1275.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -29.7471881, lat_deg: -35.4386216, height_m: 22.7, yaw_deg: 63.0, pitch_deg: 7.2,
  fx_px: 675.3, fy_px: 675.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -29.7469335, lat_deg: -35.438854, height_m: 21.1, yaw_deg: 44.2, pitch_deg: 6.3,
  fx_px: 666.1, fy_px: 666.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -29.7351687, lat_deg: -35.4448296, height_m: 11.7, yaw_deg: 26.4, pitch_deg: 5.0,
  fx_px: 757.6, fy_px: 757.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -29.7353613, lat_deg: -35.4451185, height_m: 13.9, yaw_deg: 43.3, pitch_deg: 4.8,
  fx_px: 1197.5, fy_px: 1197.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -29.7433449, lat_deg: -35.4402418, height_m: 16.1, yaw_deg: 15.3, pitch_deg: 6.3,
  fx_px: 677.6, fy_px: 677.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -29.7471878, lat_deg: -35.4387261, height_m: 16.0, yaw_deg: 43.1, pitch_deg: 4.8,
  fx_px: 508.7, fy_px: 508.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -29.7423722, lat_deg: -35.4406844, height_m: 29.5, yaw_deg: 5.2, pitch_deg: 1.6,
  fx_px: 1684.6, fy_px: 1684.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -29.7427272, lat_deg: -35.4403395, height_m: 10.8, yaw_deg: 15.4, pitch_deg: 3.2,
  fx_px: 669.7, fy_px: 669.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -29.7381245, lat_deg: -35.4430224, height_m: 32.4, yaw_deg: 56.0, pitch_deg: 5.7,
  fx_px: 745.6, fy_px: 745.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -29.7376482, lat_deg: -35.4433561, height_m: 31.9, yaw_deg: 55.8, pitch_deg: 4.1,
  fx_px: 2257.7, fy_px: 2257.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -29.7368428, lat_deg: -35.443978, height_m: 31.1, yaw_deg: 65.3, pitch_deg: 4.7,
  fx_px: 691.5, fy_px: 691.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -29.741818, lat_deg: -35.4409356, height_m: 12.9, yaw_deg: 28.4, pitch_deg: 6.4,
  fx_px: 2209.7, fy_px: 2209.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -29.7465839, lat_deg: -35.4387816, height_m: 19.2, yaw_deg: 359.3, pitch_deg: 4.8,
  fx_px: 2038.9, fy_px: 2038.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -29.7369234, lat_deg: -35.4403619, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -29.7369568, lat_deg: -35.4404317, height_m: 4.4}
- {type: lidar, name: lidar_3, lon_deg: -29.7375117, lat_deg: -35.440108, height_m: 5.7}
- {type: lidar, name: lidar_4, lon_deg: -29.7365731, lat_deg: -35.4439744, height_m: 4.7}
- {type: lidar, name: lidar_5, lon_deg: -29.7371829, lat_deg: -35.4439183, height_m: 4.4}
- {type: lidar, name: lidar_6, lon_deg: -29.7345365, lat_deg: -35.4451022, height_m: 4.6}
- {type: lidar, name: lidar_7, lon_deg: -29.740759, lat_deg: -35.4414009, height_m: 7.4}
