# Generated site 31 (seed 1): open harbour, coast facing 278 deg, 12 camera(s) and 7 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-031
description: 'Generated site 31 (seed 1): open harbour, coast facing 278 deg, 12 camera(s) and 7 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -58.5410788, lat_deg: 7.3990169}
land_file: gen-s1-031_land.geojson
domain: {lon_min_deg: -58.5495209, lat_min_deg: 7.392348, lon_max_deg: -58.5326365, lat_max_deg: 7.4056856}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 220.2
    points:
    - [-58.539354, 7.4019285]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -58.5392196, lat_deg: 7.3993454, height_m: 8.7, yaw_deg: 305.8, pitch_deg: 1.1,
  fx_px: 1182.4, fy_px: 1182.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -58.5391518, lat_deg: 7.3992208, height_m: 10.8, yaw_deg: 293.5, pitch_deg: 1.0,
  fx_px: 709.2, fy_px: 709.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -58.5397005, lat_deg: 7.3947685, height_m: 24.0, yaw_deg: 259.3, pitch_deg: 6.4,
  fx_px: 1209.0, fy_px: 1209.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -58.5398248, lat_deg: 7.3944321, height_m: 24.1, yaw_deg: 261.0, pitch_deg: 6.7,
  fx_px: 1397.9, fy_px: 1397.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -58.5395741, lat_deg: 7.3946375, height_m: 26.3, yaw_deg: 259.0, pitch_deg: 7.1,
  fx_px: 1177.3, fy_px: 1177.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -58.5394268, lat_deg: 7.3949319, height_m: 24.6, yaw_deg: 263.2, pitch_deg: 5.9,
  fx_px: 713.4, fy_px: 713.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -58.5385436, lat_deg: 7.4021037, height_m: 27.9, yaw_deg: 277.3, pitch_deg: 4.0,
  fx_px: 1964.8, fy_px: 1964.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -58.5391653, lat_deg: 7.3986527, height_m: 22.0, yaw_deg: 271.9, pitch_deg: 5.3,
  fx_px: 2310.2, fy_px: 2310.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -58.5391283, lat_deg: 7.3993179, height_m: 24.8, yaw_deg: 258.5, pitch_deg: 7.4,
  fx_px: 522.7, fy_px: 522.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -58.5391504, lat_deg: 7.3998175, height_m: 14.7, yaw_deg: 243.3, pitch_deg: 5.5,
  fx_px: 688.2, fy_px: 688.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -58.539102, lat_deg: 7.3976549, height_m: 28.1, yaw_deg: 253.2, pitch_deg: 2.0,
  fx_px: 1750.0, fy_px: 1750.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -58.5393842, lat_deg: 7.3953986, height_m: 14.7, yaw_deg: 277.0, pitch_deg: 4.3,
  fx_px: 1181.3, fy_px: 1181.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -58.5387051, lat_deg: 7.4012956, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: -58.5399575, lat_deg: 7.4020082, height_m: 4.2}
- {type: lidar, name: lidar_3, lon_deg: -58.5391583, lat_deg: 7.4000033, height_m: 4.6}
- {type: lidar, name: lidar_4, lon_deg: -58.5389626, lat_deg: 7.4009274, height_m: 5.8}
- {type: lidar, name: lidar_5, lon_deg: -58.5389227, lat_deg: 7.4008179, height_m: 6.7}
- {type: lidar, name: lidar_6, lon_deg: -58.5390254, lat_deg: 7.4008222, height_m: 6.6}
- {type: lidar, name: lidar_7, lon_deg: -58.5391727, lat_deg: 7.4001378, height_m: 6.3}
