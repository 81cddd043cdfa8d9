# Generated site 71 (seed 1): basin harbour, coast facing 282 deg, 16 camera(s) and 6 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-071
description: 'Generated site 71 (seed 1): basin harbour, coast facing 282 deg, 16 camera(s) and 6 LiDAR(s) (4 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -45.6598939, lat_deg: -15.7013459}
land_file: gen-s1-071_land.geojson
domain: {lon_min_deg: -45.6687506, lat_min_deg: -15.7093166, lon_max_deg: -45.6510378, lat_max_deg: -15.6933749}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 307.6
    points:
    - [-45.6589133, -15.7038445]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -45.6562303, lat_deg: -15.6992321, height_m: 19.5, yaw_deg: 255.3, pitch_deg: 6.0,
  fx_px: 471.8, fy_px: 471.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -45.6563391, lat_deg: -15.699264, height_m: 16.9, yaw_deg: 262.5, pitch_deg: 5.3,
  fx_px: 448.1, fy_px: 448.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -45.6561011, lat_deg: -15.6999106, height_m: 22.1, yaw_deg: 297.5, pitch_deg: 7.7,
  fx_px: 1202.7, fy_px: 1202.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -45.6558967, lat_deg: -15.7002847, height_m: 20.6, yaw_deg: 304.9, pitch_deg: 7.0,
  fx_px: 741.0, fy_px: 741.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -45.656269, lat_deg: -15.7002163, height_m: 19.5, yaw_deg: 291.8, pitch_deg: 6.7,
  fx_px: 1223.1, fy_px: 1223.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -45.6560753, lat_deg: -15.6995353, height_m: 22.3, yaw_deg: 281.5, pitch_deg: 7.4,
  fx_px: 1175.4, fy_px: 1175.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -45.6575581, lat_deg: -15.7034998, height_m: 13.7, yaw_deg: 308.3, pitch_deg: 1.7,
  fx_px: 745.6, fy_px: 745.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -45.6575192, lat_deg: -15.7033527, height_m: 13.2, yaw_deg: 297.7, pitch_deg: 1.8,
  fx_px: 676.3, fy_px: 676.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -45.65776, lat_deg: -15.7057798, height_m: 22.7, yaw_deg: 303.0, pitch_deg: 3.5,
  fx_px: 1311.3, fy_px: 1311.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -45.6559443, lat_deg: -15.6966012, height_m: 20.2, yaw_deg: 281.3, pitch_deg: 7.7,
  fx_px: 1791.7, fy_px: 1791.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -45.65768, lat_deg: -15.7035991, height_m: 28.7, yaw_deg: 260.0, pitch_deg: 6.0,
  fx_px: 1234.4, fy_px: 1234.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -45.6559734, lat_deg: -15.6964669, height_m: 8.8, yaw_deg: 288.5, pitch_deg: 4.4,
  fx_px: 2116.9, fy_px: 2116.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -45.6562238, lat_deg: -15.6970675, height_m: 17.0, yaw_deg: 309.3, pitch_deg: 4.1,
  fx_px: 2337.8, fy_px: 2337.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -45.6563883, lat_deg: -15.7010877, height_m: 23.6, yaw_deg: 301.3, pitch_deg: 5.4,
  fx_px: 1181.9, fy_px: 1181.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -45.6563248, lat_deg: -15.6979815, height_m: 22.1, yaw_deg: 310.9, pitch_deg: 7.0,
  fx_px: 465.3, fy_px: 465.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -45.6566475, lat_deg: -15.7017475, height_m: 27.9, yaw_deg: 307.1, pitch_deg: 3.9,
  fx_px: 492.0, fy_px: 492.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -45.660649, lat_deg: -15.7055516, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: -45.6605724, lat_deg: -15.7050306, height_m: 6.5}
- {type: lidar, name: lidar_3, lon_deg: -45.6579096, lat_deg: -15.7046542, height_m: 6.1}
- {type: lidar, name: lidar_4, lon_deg: -45.6579301, lat_deg: -15.7041837, height_m: 7.0}
- {type: lidar, name: lidar_5, lon_deg: -45.6578587, lat_deg: -15.7043421, height_m: 6.6}
- {type: lidar, name: lidar_6, lon_deg: -45.6578271, lat_deg: -15.7036795, height_m: 5.1}
