# Generated site 63 (seed 1): open harbour, coast facing 18 deg, 20 camera(s) and 13 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-063
description: 'Generated site 63 (seed 1): open harbour, coast facing 18 deg, 20 camera(s) and 13 LiDAR(s) (5 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 177.3873689, lat_deg: 7.2540337}
land_file: gen-s1-063_land.geojson
domain: {lon_min_deg: 177.3785905, lat_min_deg: 7.2451114, lon_max_deg: 177.3961477, lat_max_deg: 7.2629558}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.3
    points:
    - [177.3844373, 7.252055]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 177.3891751, lat_deg: 7.2506054, height_m: 13.8, yaw_deg: 30.8, pitch_deg: 1.8,
  fx_px: 1437.5, fy_px: 1437.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 177.3891073, lat_deg: 7.2506926, height_m: 12.8, yaw_deg: 39.3, pitch_deg: 1.4,
  fx_px: 1532.8, fy_px: 1532.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 177.3892464, lat_deg: 7.2505338, height_m: 10.8, yaw_deg: 29.6, pitch_deg: 1.5,
  fx_px: 1665.0, fy_px: 1665.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 177.3891954, lat_deg: 7.2506518, height_m: 11.1, yaw_deg: 38.6, pitch_deg: 1.8,
  fx_px: 1591.1, fy_px: 1591.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 177.3826739, lat_deg: 7.2519649, height_m: 16.4, yaw_deg: 5.5, pitch_deg: 6.8,
  fx_px: 2015.9, fy_px: 2015.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 177.3826462, lat_deg: 7.2520363, height_m: 17.7, yaw_deg: 358.3, pitch_deg: 6.5,
  fx_px: 1861.5, fy_px: 1861.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 177.3824382, lat_deg: 7.2521734, height_m: 17.2, yaw_deg: 16.6, pitch_deg: 6.1,
  fx_px: 1868.0, fy_px: 1868.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 177.3826775, lat_deg: 7.251895, height_m: 17.7, yaw_deg: 18.3, pitch_deg: 7.8,
  fx_px: 2240.0, fy_px: 2240.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 177.3880938, lat_deg: 7.2506545, height_m: 17.5, yaw_deg: 10.7, pitch_deg: 3.1,
  fx_px: 1843.1, fy_px: 1843.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 177.3876493, lat_deg: 7.2508265, height_m: 17.6, yaw_deg: 8.6, pitch_deg: 2.3,
  fx_px: 1508.3, fy_px: 1508.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 177.3823537, lat_deg: 7.2521231, height_m: 30.6, yaw_deg: 45.1, pitch_deg: 6.8,
  fx_px: 1998.8, fy_px: 1998.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 177.381714, lat_deg: 7.2528136, height_m: 10.7, yaw_deg: 25.3, pitch_deg: 5.3,
  fx_px: 1960.7, fy_px: 1960.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 177.3836744, lat_deg: 7.2514242, height_m: 29.4, yaw_deg: 31.8, pitch_deg: 7.6,
  fx_px: 600.1, fy_px: 600.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 177.3810845, lat_deg: 7.2531761, height_m: 10.1, yaw_deg: 21.6, pitch_deg: 7.9,
  fx_px: 477.7, fy_px: 477.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 177.3854958, lat_deg: 7.2511579, height_m: 30.6, yaw_deg: 14.4, pitch_deg: 1.1,
  fx_px: 609.6, fy_px: 609.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 177.3864194, lat_deg: 7.2510036, height_m: 14.6, yaw_deg: 21.2, pitch_deg: 1.2,
  fx_px: 2101.8, fy_px: 2101.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 177.389214, lat_deg: 7.2505894, height_m: 27.7, yaw_deg: 351.5, pitch_deg: 1.8,
  fx_px: 595.4, fy_px: 595.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 177.3922721, lat_deg: 7.2495758, height_m: 30.1, yaw_deg: 27.0, pitch_deg: 5.0,
  fx_px: 448.6, fy_px: 448.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 177.3924502, lat_deg: 7.2493601, height_m: 22.8, yaw_deg: 345.3, pitch_deg: 6.8,
  fx_px: 521.8, fy_px: 521.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 177.3874144, lat_deg: 7.2508877, height_m: 11.4, yaw_deg: 344.4, pitch_deg: 2.9,
  fx_px: 1166.2, fy_px: 1166.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 177.3837135, lat_deg: 7.2515699, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: 177.3846077, lat_deg: 7.252592, height_m: 4.5}
- {type: lidar, name: lidar_3, lon_deg: 177.3811434, lat_deg: 7.2533124, height_m: 6.7}
- {type: lidar, name: lidar_4, lon_deg: 177.3831527, lat_deg: 7.2517635, height_m: 6.1}
- {type: lidar, name: lidar_5, lon_deg: 177.3811344, lat_deg: 7.2533017, height_m: 6.4}
- {type: lidar, name: lidar_6, lon_deg: 177.3820706, lat_deg: 7.2525485, height_m: 6.9}
- {type: lidar, name: lidar_7, lon_deg: 177.3864752, lat_deg: 7.2510683, height_m: 6.9}
- {type: lidar, name: lidar_8, lon_deg: 177.3864819, lat_deg: 7.2509153, height_m: 6.2}
- {type: lidar, name: lidar_9, lon_deg: 177.3865995, lat_deg: 7.2510348, height_m: 4.3}
- {type: lidar, name: lidar_10, lon_deg: 177.3869354, lat_deg: 7.2510306, height_m: 4.1}
- {type: lidar, name: lidar_11, lon_deg: 177.3866, lat_deg: 7.250748, height_m: 4.0}
- {type: lidar, name: lidar_12, lon_deg: 177.3864943, lat_deg: 7.251143, height_m: 4.2}
- {type: lidar, name: lidar_13, lon_deg: 177.3811913, lat_deg: 7.2532811, height_m: 5.2}
