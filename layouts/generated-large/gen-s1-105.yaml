# Generated site 105 (seed 1): basin harbour, coast facing 151 deg, 16 camera(s) and 10 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-105
description: 'Generated site 105 (seed 1): basin harbour, coast facing 151 deg, 16 camera(s) and 10 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 108.6297718, lat_deg: -51.2181102}
land_file: gen-s1-105_land.geojson
domain: {lon_min_deg: 108.6163769, lat_min_deg: -51.2268676, lon_max_deg: 108.6431615, lat_max_deg: -51.2093512}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 298.1
    points:
    - [108.6267266, -51.21702]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 108.6171424, lat_deg: -51.2184211, height_m: 26.2, yaw_deg: 128.5, pitch_deg: 7.3,
  fx_px: 1303.8, fy_px: 1303.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 108.6168753, lat_deg: -51.2183038, height_m: 28.7, yaw_deg: 142.6, pitch_deg: 8.0,
  fx_px: 1345.2, fy_px: 1345.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 108.6267232, lat_deg: -51.2152777, height_m: 30.7, yaw_deg: 146.5, pitch_deg: 3.6,
  fx_px: 696.4, fy_px: 696.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 108.626438, lat_deg: -51.2153543, height_m: 27.8, yaw_deg: 147.1, pitch_deg: 4.4,
  fx_px: 612.5, fy_px: 612.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 108.6266555, lat_deg: -51.2152118, height_m: 29.7, yaw_deg: 140.7, pitch_deg: 3.0,
  fx_px: 651.4, fy_px: 651.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 108.6347725, lat_deg: -51.2132223, height_m: 24.3, yaw_deg: 129.4, pitch_deg: 1.5,
  fx_px: 1350.2, fy_px: 1350.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 108.6350107, lat_deg: -51.2131251, height_m: 25.0, yaw_deg: 119.2, pitch_deg: 1.0,
  fx_px: 1157.6, fy_px: 1157.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 108.6353597, lat_deg: -51.2128603, height_m: 9.5, yaw_deg: 119.0, pitch_deg: 3.2,
  fx_px: 1145.8, fy_px: 1145.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 108.6325313, lat_deg: -51.2138424, height_m: 19.6, yaw_deg: 125.8, pitch_deg: 7.7,
  fx_px: 1324.5, fy_px: 1324.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 108.627217, lat_deg: -51.2151074, height_m: 26.5, yaw_deg: 133.8, pitch_deg: 4.2,
  fx_px: 2172.6, fy_px: 2172.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 108.6282194, lat_deg: -51.2148168, height_m: 17.2, yaw_deg: 118.0, pitch_deg: 6.9,
  fx_px: 1149.2, fy_px: 1149.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 108.6251794, lat_deg: -51.2155047, height_m: 21.5, yaw_deg: 176.9, pitch_deg: 1.9,
  fx_px: 2451.2, fy_px: 2451.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 108.629752, lat_deg: -51.2142738, height_m: 27.1, yaw_deg: 119.7, pitch_deg: 3.4,
  fx_px: 454.0, fy_px: 454.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 108.6366544, lat_deg: -51.2123837, height_m: 29.6, yaw_deg: 130.5, pitch_deg: 4.1,
  fx_px: 2536.3, fy_px: 2536.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 108.6252747, lat_deg: -51.2154729, height_m: 20.5, yaw_deg: 175.1, pitch_deg: 6.0,
  fx_px: 2553.0, fy_px: 2553.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 108.6258536, lat_deg: -51.2153857, height_m: 9.5, yaw_deg: 116.5, pitch_deg: 3.6,
  fx_px: 2536.0, fy_px: 2536.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 108.629393, lat_deg: -51.2183067, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: 108.629135, lat_deg: -51.2183978, height_m: 6.3}
- {type: lidar, name: lidar_3, lon_deg: 108.6302011, lat_deg: -51.2179895, height_m: 5.1}
- {type: lidar, name: lidar_4, lon_deg: 108.6293184, lat_deg: -51.2145833, height_m: 4.3}
- {type: lidar, name: lidar_5, lon_deg: 108.6295367, lat_deg: -51.2145102, height_m: 4.3}
- {type: lidar, name: lidar_6, lon_deg: 108.6294072, lat_deg: -51.2141038, height_m: 4.2}
- {type: lidar, name: lidar_7, lon_deg: 108.6295588, lat_deg: -51.2145686, height_m: 4.0}
- {type: lidar, name: lidar_8, lon_deg: 108.6218594, lat_deg: -51.2163685, height_m: 6.3}
- {type: lidar, name: lidar_9, lon_deg: 108.6237652, lat_deg: -51.2159878, height_m: 6.5}
- {type: lidar, name: lidar_10, lon_deg: 108.6205997, lat_deg: -51.2169051, height_m: 7.3}
