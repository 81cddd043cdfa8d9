# Generated site 117 (seed 1): open harbour, coast facing 280 deg, 28 camera(s) and 12 LiDAR(s) (7 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-117
description: 'Generated site 117 (seed 1): open harbour, coast facing 280 deg, 28 camera(s) and 12 LiDAR(s) (7 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 66.4792874, lat_deg: -51.9238458}
land_file: gen-s1-117_land.geojson
domain: {lon_min_deg: 66.4659913, lat_min_deg: -51.9322017, lon_max_deg: 66.4925785, lat_max_deg: -51.9154883}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 256.3
    points:
    - [66.4825359, -51.9203305]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 66.4841275, lat_deg: -51.9200491, height_m: 16.5, yaw_deg: 295.2, pitch_deg: 4.2,
  fx_px: 680.7, fy_px: 680.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 66.4845472, lat_deg: -51.9199209, height_m: 13.8, yaw_deg: 295.1, pitch_deg: 4.4,
  fx_px: 708.7, fy_px: 708.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 66.4816411, lat_deg: -51.9291565, height_m: 16.7, yaw_deg: 259.0, pitch_deg: 3.0,
  fx_px: 696.9, fy_px: 696.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 66.4817555, lat_deg: -51.9291151, height_m: 13.8, yaw_deg: 247.3, pitch_deg: 2.6,
  fx_px: 683.1, fy_px: 683.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 66.4819074, lat_deg: -51.9292453, height_m: 14.6, yaw_deg: 253.3, pitch_deg: 2.7,
  fx_px: 667.7, fy_px: 667.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 66.4835218, lat_deg: -51.9182241, height_m: 25.1, yaw_deg: 286.5, pitch_deg: 3.2,
  fx_px: 2198.0, fy_px: 2198.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 66.483887, lat_deg: -51.9180852, height_m: 22.6, yaw_deg: 278.6, pitch_deg: 2.4,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 66.4835153, lat_deg: -51.9182992, height_m: 24.6, yaw_deg: 282.6, pitch_deg: 2.9,
  fx_px: 2492.8, fy_px: 2492.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 66.4818108, lat_deg: -51.9286358, height_m: 24.7, yaw_deg: 261.9, pitch_deg: 7.2,
  fx_px: 578.5, fy_px: 578.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 66.4816345, lat_deg: -51.9285369, height_m: 25.9, yaw_deg: 272.1, pitch_deg: 7.7,
  fx_px: 530.8, fy_px: 530.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 66.4818373, lat_deg: -51.9285247, height_m: 22.3, yaw_deg: 261.0, pitch_deg: 7.0,
  fx_px: 557.1, fy_px: 557.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 66.4836721, lat_deg: -51.9186307, height_m: 21.5, yaw_deg: 307.7, pitch_deg: 3.9,
  fx_px: 1239.4, fy_px: 1239.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 66.4839445, lat_deg: -51.918828, height_m: 20.0, yaw_deg: 310.8, pitch_deg: 3.9,
  fx_px: 1301.0, fy_px: 1301.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 66.4837518, lat_deg: -51.9186668, height_m: 20.5, yaw_deg: 309.2, pitch_deg: 4.8,
  fx_px: 758.9, fy_px: 758.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 66.4815503, lat_deg: -51.9261482, height_m: 29.3, yaw_deg: 277.3, pitch_deg: 2.0,
  fx_px: 2132.7, fy_px: 2132.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 66.4817039, lat_deg: -51.9283979, height_m: 12.1, yaw_deg: 271.8, pitch_deg: 2.5,
  fx_px: 1750.4, fy_px: 1750.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 66.4818671, lat_deg: -51.9279683, height_m: 21.5, yaw_deg: 310.5, pitch_deg: 3.2,
  fx_px: 1398.1, fy_px: 1398.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 66.4816398, lat_deg: -51.9272352, height_m: 19.3, yaw_deg: 283.4, pitch_deg: 4.6,
  fx_px: 1850.9, fy_px: 1850.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 66.4835019, lat_deg: -51.9239046, height_m: 9.7, yaw_deg: 264.4, pitch_deg: 3.7,
  fx_px: 465.5, fy_px: 465.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 66.4818548, lat_deg: -51.9278242, height_m: 27.3, yaw_deg: 278.0, pitch_deg: 3.0,
  fx_px: 1879.3, fy_px: 1879.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 66.4836173, lat_deg: -51.9186525, height_m: 24.3, yaw_deg: 267.0, pitch_deg: 2.5,
  fx_px: 497.1, fy_px: 497.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 66.4838178, lat_deg: -51.9225495, height_m: 18.2, yaw_deg: 291.3, pitch_deg: 2.5,
  fx_px: 1599.4, fy_px: 1599.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_23, lon_deg: 66.4816391, lat_deg: -51.9288553, height_m: 33.4, yaw_deg: 282.8, pitch_deg: 2.7,
  fx_px: 1313.4, fy_px: 1313.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_24, lon_deg: 66.4828445, lat_deg: -51.9247934, height_m: 19.0, yaw_deg: 277.6, pitch_deg: 3.0,
  fx_px: 1187.8, fy_px: 1187.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_25, lon_deg: 66.483431, lat_deg: -51.9242012, height_m: 14.5, yaw_deg: 252.4, pitch_deg: 2.9,
  fx_px: 590.6, fy_px: 590.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_26, lon_deg: 66.48189, lat_deg: -51.9284738, height_m: 19.9, yaw_deg: 310.6, pitch_deg: 1.2,
  fx_px: 1596.9, fy_px: 1596.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_27, lon_deg: 66.483869, lat_deg: -51.9226176, height_m: 19.2, yaw_deg: 310.5, pitch_deg: 5.3,
  fx_px: 1727.0, fy_px: 1727.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_28, lon_deg: 66.4838895, lat_deg: -51.9219134, height_m: 31.5, yaw_deg: 247.4, pitch_deg: 3.8,
  fx_px: 1304.9, fy_px: 1304.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 66.4810548, lat_deg: -51.9201757, height_m: 5.2}
- {type: lidar, name: lidar_2, lon_deg: 66.4840579, lat_deg: -51.9210366, height_m: 6.2}
- {type: lidar, name: lidar_3, lon_deg: 66.4837552, lat_deg: -51.919004, height_m: 7.6}
- {type: lidar, name: lidar_4, lon_deg: 66.4837894, lat_deg: -51.9190462, height_m: 7.9}
- {type: lidar, name: lidar_5, lon_deg: 66.4839741, lat_deg: -51.9187705, height_m: 7.9}
- {type: lidar, name: lidar_6, lon_deg: 66.4838842, lat_deg: -51.9188043, height_m: 7.7}
- {type: lidar, name: lidar_7, lon_deg: 66.4836405, lat_deg: -51.9236593, height_m: 5.7}
- {type: lidar, name: lidar_8, lon_deg: 66.4837513, lat_deg: -51.9191109, height_m: 6.8}
- {type: lidar, name: lidar_9, lon_deg: 66.4842331, lat_deg: -51.9170274, height_m: 4.3}
- {type: lidar, name: lidar_10, lon_deg: 66.4834973, lat_deg: -51.917881, height_m: 6.1}
- {type: lidar, name: lidar_11, lon_deg: 66.4840053, lat_deg: -51.9172347, height_m: 6.3}
- {type: lidar, name: lidar_12, lon_deg: 66.4843678, lat_deg: -51.9176788, height_m: 5.6}
