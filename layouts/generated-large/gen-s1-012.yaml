# Generated site 12 (seed 1): open harbour, coast facing 103 deg, 20 camera(s) and 9 LiDAR(s) (6 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-012
description: 'Generated site 12 (seed 1): open harbour, coast facing 103 deg, 20 camera(s) and 9 LiDAR(s) (6 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -4.1977892, lat_deg: -55.6509992}
land_file: gen-s1-012_land.geojson
domain: {lon_min_deg: -4.2134518, lat_min_deg: -55.6594483, lon_max_deg: -4.1821334, lat_max_deg: -55.642548}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 269.4
    points:
    - [-4.2009031, -55.6527725]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -4.2022344, lat_deg: -55.6499212, height_m: 9.3, yaw_deg: 95.4, pitch_deg: 1.1,
  fx_px: 635.1, fy_px: 635.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -4.2021744, lat_deg: -55.6500295, height_m: 12.0, yaw_deg: 91.8, pitch_deg: 1.0,
  fx_px: 735.4, fy_px: 735.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -4.2008359, lat_deg: -55.6471967, height_m: 31.0, yaw_deg: 93.7, pitch_deg: 5.0,
  fx_px: 688.8, fy_px: 688.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -4.2005472, lat_deg: -55.6470847, height_m: 31.6, yaw_deg: 88.4, pitch_deg: 5.6,
  fx_px: 586.8, fy_px: 586.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -4.200988, lat_deg: -55.647087, height_m: 28.6, yaw_deg: 103.3, pitch_deg: 4.0,
  fx_px: 607.9, fy_px: 607.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -4.2029143, lat_deg: -55.6504577, height_m: 17.4, yaw_deg: 106.9, pitch_deg: 6.2,
  fx_px: 738.1, fy_px: 738.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -4.203044, lat_deg: -55.6505254, height_m: 16.4, yaw_deg: 107.8, pitch_deg: 5.9,
  fx_px: 691.1, fy_px: 691.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -4.2031913, lat_deg: -55.6544906, height_m: 20.7, yaw_deg: 75.3, pitch_deg: 5.1,
  fx_px: 2001.7, fy_px: 2001.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -4.2032483, lat_deg: -55.6545097, height_m: 23.1, yaw_deg: 71.8, pitch_deg: 5.0,
  fx_px: 2382.1, fy_px: 2382.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -4.2039094, lat_deg: -55.655877, height_m: 20.4, yaw_deg: 110.8, pitch_deg: 5.3,
  fx_px: 658.0, fy_px: 658.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -4.2029393, lat_deg: -55.6546597, height_m: 13.2, yaw_deg: 119.6, pitch_deg: 7.6,
  fx_px: 582.3, fy_px: 582.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -4.2026472, lat_deg: -55.6517798, height_m: 16.0, yaw_deg: 92.9, pitch_deg: 7.1,
  fx_px: 490.7, fy_px: 490.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -4.2018127, lat_deg: -55.6496356, height_m: 16.4, yaw_deg: 100.9, pitch_deg: 4.6,
  fx_px: 693.4, fy_px: 693.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -4.2000915, lat_deg: -55.6464547, height_m: 18.5, yaw_deg: 82.8, pitch_deg: 4.5,
  fx_px: 707.8, fy_px: 707.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -4.2004386, lat_deg: -55.6444109, height_m: 8.4, yaw_deg: 113.1, pitch_deg: 3.4,
  fx_px: 756.4, fy_px: 756.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -4.2039148, lat_deg: -55.6557878, height_m: 25.1, yaw_deg: 106.5, pitch_deg: 3.4,
  fx_px: 1835.0, fy_px: 1835.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -4.2035647, lat_deg: -55.6538554, height_m: 27.0, yaw_deg: 84.1, pitch_deg: 3.7,
  fx_px: 506.1, fy_px: 506.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -4.2007165, lat_deg: -55.647207, height_m: 12.7, yaw_deg: 117.2, pitch_deg: 5.1,
  fx_px: 2293.0, fy_px: 2293.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -4.2000344, lat_deg: -55.6452727, height_m: 16.1, yaw_deg: 122.0, pitch_deg: 6.8,
  fx_px: 2477.1, fy_px: 2477.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -4.2007184, lat_deg: -55.6488512, height_m: 26.6, yaw_deg: 70.3, pitch_deg: 3.5,
  fx_px: 712.5, fy_px: 712.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -4.1990994, lat_deg: -55.6530029, height_m: 4.0}
- {type: lidar, name: lidar_2, lon_deg: -4.1992384, lat_deg: -55.6529483, height_m: 4.0}
- {type: lidar, name: lidar_3, lon_deg: -4.2026981, lat_deg: -55.6519907, height_m: 5.4}
- {type: lidar, name: lidar_4, lon_deg: -4.2034051, lat_deg: -55.6533732, height_m: 7.0}
- {type: lidar, name: lidar_5, lon_deg: -4.2028881, lat_deg: -55.6546411, height_m: 6.9}
- {type: lidar, name: lidar_6, lon_deg: -4.2031064, lat_deg: -55.6542264, height_m: 4.1}
- {type: lidar, name: lidar_7, lon_deg: -4.2035593, lat_deg: -55.6539842, height_m: 4.0}
- {type: lidar, name: lidar_8, lon_deg: -4.2034197, lat_deg: -55.6534748, height_m: 7.6}
- {type: lidar, name: lidar_9, lon_deg: -4.2029816, lat_deg: -55.6526187, height_m: 6.0}
