# Generated site 99 (seed 1): estuary harbour, coast facing 208 deg, 22 camera(s) and 13 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-099
description: 'Generated site 99 (seed 1): estuary harbour, coast facing 208 deg, 22 camera(s) and 13 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 105.6938595, lat_deg: -15.2722142}
land_file: gen-s1-099_land.geojson
domain: {lon_min_deg: 105.6842134, lat_min_deg: -15.2807489, lon_max_deg: 105.7035048, lat_max_deg: -15.2636791}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 200.2
    points:
    - [105.6915365, -15.2693969]
    - [105.710796, -15.2335609]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 105.7022348, lat_deg: -15.2710217, height_m: 10.0, yaw_deg: 201.8, pitch_deg: 2.0,
  fx_px: 512.3, fy_px: 512.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 105.7024295, lat_deg: -15.2710453, height_m: 12.5, yaw_deg: 178.7, pitch_deg: 2.0,
  fx_px: 498.3, fy_px: 498.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 105.7023668, lat_deg: -15.271011, height_m: 12.4, yaw_deg: 198.3, pitch_deg: 2.7,
  fx_px: 536.9, fy_px: 536.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 105.7023909, lat_deg: -15.2710389, height_m: 10.7, yaw_deg: 183.4, pitch_deg: 2.8,
  fx_px: 501.4, fy_px: 501.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 105.7007594, lat_deg: -15.2700395, height_m: 18.0, yaw_deg: 193.4, pitch_deg: 5.6,
  fx_px: 2488.9, fy_px: 2488.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 105.7008647, lat_deg: -15.2695938, height_m: 17.8, yaw_deg: 172.9, pitch_deg: 5.0,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 105.7005556, lat_deg: -15.2696433, height_m: 16.1, yaw_deg: 203.1, pitch_deg: 5.8,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 105.7010566, lat_deg: -15.2703261, height_m: 18.6, yaw_deg: 198.6, pitch_deg: 5.9,
  fx_px: 2186.8, fy_px: 2186.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 105.6918128, lat_deg: -15.2660331, height_m: 19.6, yaw_deg: 217.8, pitch_deg: 1.9,
  fx_px: 1590.2, fy_px: 1590.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 105.6915444, lat_deg: -15.2656801, height_m: 18.0, yaw_deg: 212.7, pitch_deg: 2.4,
  fx_px: 1479.0, fy_px: 1479.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 105.6950551, lat_deg: -15.267661, height_m: 16.4, yaw_deg: 212.6, pitch_deg: 5.5,
  fx_px: 1169.1, fy_px: 1169.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 105.6951616, lat_deg: -15.2678173, height_m: 15.6, yaw_deg: 182.8, pitch_deg: 4.8,
  fx_px: 2580.8, fy_px: 2580.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 105.6974298, lat_deg: -15.2685955, height_m: 23.3, yaw_deg: 187.3, pitch_deg: 2.3,
  fx_px: 557.1, fy_px: 557.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 105.6985198, lat_deg: -15.2693028, height_m: 10.4, yaw_deg: 197.0, pitch_deg: 3.4,
  fx_px: 492.9, fy_px: 492.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 105.6968137, lat_deg: -15.2683093, height_m: 21.8, yaw_deg: 195.6, pitch_deg: 4.8,
  fx_px: 1529.3, fy_px: 1529.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 105.691032, lat_deg: -15.2657876, height_m: 11.0, yaw_deg: 228.2, pitch_deg: 7.5,
  fx_px: 2318.1, fy_px: 2318.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 105.6981957, lat_deg: -15.2691284, height_m: 19.8, yaw_deg: 220.3, pitch_deg: 6.1,
  fx_px: 708.5, fy_px: 708.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 105.6993156, lat_deg: -15.2695183, height_m: 26.5, yaw_deg: 196.7, pitch_deg: 5.7,
  fx_px: 458.8, fy_px: 458.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 105.6917163, lat_deg: -15.2660159, height_m: 21.0, yaw_deg: 190.9, pitch_deg: 2.4,
  fx_px: 2018.1, fy_px: 2018.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: 105.7014155, lat_deg: -15.2705494, height_m: 22.4, yaw_deg: 242.4, pitch_deg: 1.9,
  fx_px: 656.2, fy_px: 656.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: 105.7016661, lat_deg: -15.2706291, height_m: 17.3, yaw_deg: 208.1, pitch_deg: 5.4,
  fx_px: 591.4, fy_px: 591.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_22, lon_deg: 105.6966397, lat_deg: -15.2683421, height_m: 8.4, yaw_deg: 188.7, pitch_deg: 5.3,
  fx_px: 603.4, fy_px: 603.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 105.690581, lat_deg: -15.2686784, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: 105.6905922, lat_deg: -15.2687041, height_m: 4.9}
- {type: lidar, name: lidar_3, lon_deg: 105.6924807, lat_deg: -15.2649997, height_m: 7.9}
- {type: lidar, name: lidar_4, lon_deg: 105.6926901, lat_deg: -15.2697468, height_m: 5.8}
- {type: lidar, name: lidar_5, lon_deg: 105.6951415, lat_deg: -15.2677828, height_m: 5.1}
- {type: lidar, name: lidar_6, lon_deg: 105.6918808, lat_deg: -15.2662064, height_m: 4.3}
- {type: lidar, name: lidar_7, lon_deg: 105.6917221, lat_deg: -15.2661704, height_m: 6.7}
- {type: lidar, name: lidar_8, lon_deg: 105.6958804, lat_deg: -15.2681153, height_m: 6.6}
- {type: lidar, name: lidar_9, lon_deg: 105.6951373, lat_deg: -15.267801, height_m: 7.9}
- {type: lidar, name: lidar_10, lon_deg: 105.6950814, lat_deg: -15.2678216, height_m: 7.2}
- {type: lidar, name: lidar_11, lon_deg: 105.6950716, lat_deg: -15.2677796, height_m: 8.0}
- {type: lidar, name: lidar_12, lon_deg: 105.6952438, lat_deg: -15.2677799, height_m: 7.0}
- {type: lidar, name: lidar_13, lon_deg: 105.6963169, lat_deg: -15.2682315, height_m: 7.6}
