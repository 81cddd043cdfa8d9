# Generated site 91 (seed 1): estuary harbour, coast facing 149 deg, 21 camera(s) and 12 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-091
description: 'Generated site 91 (seed 1): estuary harbour, coast facing 149 deg, 21 camera(s) and 12 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -31.1995282, lat_deg: 13.9863497}
land_file: gen-s1-091_land.geojson
domain: {lon_min_deg: -31.210861, lat_min_deg: 13.9789324, lon_max_deg: -31.1881948, lat_max_deg: 13.9937664}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 155.9
    points:
    - [-31.1988601, 13.9883425]
    - [-31.2236109, 14.0280045]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -31.1958257, lat_deg: 13.9928901, height_m: 29.5, yaw_deg: 177.7, pitch_deg: 1.7,
  fx_px: 1296.5, fy_px: 1296.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -31.1955235, lat_deg: 13.9930263, height_m: 27.7, yaw_deg: 171.0, pitch_deg: 1.4,
  fx_px: 1285.8, fy_px: 1285.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -31.1957928, lat_deg: 13.9928421, height_m: 29.4, yaw_deg: 181.9, pitch_deg: 1.3,
  fx_px: 1311.9, fy_px: 1311.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -31.1961538, lat_deg: 13.9928012, height_m: 32.4, yaw_deg: 160.8, pitch_deg: 1.3,
  fx_px: 1263.3, fy_px: 1263.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -31.2039823, lat_deg: 13.9890356, height_m: 11.0, yaw_deg: 153.5, pitch_deg: 6.3,
  fx_px: 1243.5, fy_px: 1243.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -31.2038337, lat_deg: 13.9894846, height_m: 12.3, yaw_deg: 157.3, pitch_deg: 6.4,
  fx_px: 1243.5, fy_px: 1243.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -31.2043019, lat_deg: 13.9887916, height_m: 9.6, yaw_deg: 138.7, pitch_deg: 7.0,
  fx_px: 1427.2, fy_px: 1427.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -31.2040571, lat_deg: 13.989003, height_m: 12.6, yaw_deg: 143.0, pitch_deg: 5.7,
  fx_px: 1315.0, fy_px: 1315.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -31.1983466, lat_deg: 13.9922321, height_m: 13.2, yaw_deg: 165.6, pitch_deg: 7.7,
  fx_px: 1989.1, fy_px: 1989.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -31.198302, lat_deg: 13.9924315, height_m: 14.5, yaw_deg: 179.2, pitch_deg: 6.8,
  fx_px: 2373.1, fy_px: 2373.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -31.1961186, lat_deg: 13.9928085, height_m: 18.8, yaw_deg: 166.8, pitch_deg: 2.1,
  fx_px: 1253.0, fy_px: 1253.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: -31.2040111, lat_deg: 13.9889353, height_m: 20.4, yaw_deg: 171.7, pitch_deg: 6.6,
  fx_px: 488.2, fy_px: 488.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: -31.2051953, lat_deg: 13.9877777, height_m: 9.7, yaw_deg: 171.5, pitch_deg: 6.1,
  fx_px: 685.7, fy_px: 685.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: -31.1991697, lat_deg: 13.9915608, height_m: 29.9, yaw_deg: 165.4, pitch_deg: 6.5,
  fx_px: 520.5, fy_px: 520.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: -31.2023977, lat_deg: 13.9891901, height_m: 16.3, yaw_deg: 153.6, pitch_deg: 5.4,
  fx_px: 1538.7, fy_px: 1538.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: -31.204656, lat_deg: 13.9884312, height_m: 19.4, yaw_deg: 119.0, pitch_deg: 3.2,
  fx_px: 2376.5, fy_px: 2376.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: -31.2013987, lat_deg: 13.989299, height_m: 25.2, yaw_deg: 129.7, pitch_deg: 2.3,
  fx_px: 1262.9, fy_px: 1262.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: -31.2055704, lat_deg: 13.9874579, height_m: 28.2, yaw_deg: 113.8, pitch_deg: 5.1,
  fx_px: 682.5, fy_px: 682.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: -31.1964154, lat_deg: 13.9928919, height_m: 14.4, yaw_deg: 146.1, pitch_deg: 4.4,
  fx_px: 2015.9, fy_px: 2015.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_20, lon_deg: -31.2065165, lat_deg: 13.9863959, height_m: 30.0, yaw_deg: 135.2, pitch_deg: 7.0,
  fx_px: 2133.0, fy_px: 2133.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_21, lon_deg: -31.2005988, lat_deg: 13.9897729, height_m: 25.9, yaw_deg: 114.9, pitch_deg: 4.4,
  fx_px: 1177.5, fy_px: 1177.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -31.1996256, lat_deg: 13.9881305, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -31.2014609, lat_deg: 13.9909324, height_m: 7.9}
- {type: lidar, name: lidar_3, lon_deg: -31.1983161, lat_deg: 13.9889096, height_m: 7.2}
- {type: lidar, name: lidar_4, lon_deg: -31.1988502, lat_deg: 13.9918364, height_m: 5.0}
- {type: lidar, name: lidar_5, lon_deg: -31.2026922, lat_deg: 13.9890656, height_m: 7.8}
- {type: lidar, name: lidar_6, lon_deg: -31.2027812, lat_deg: 13.9890155, height_m: 8.0}
- {type: lidar, name: lidar_7, lon_deg: -31.1971867, lat_deg: 13.9925888, height_m: 6.8}
- {type: lidar, name: lidar_8, lon_deg: -31.201471, lat_deg: 13.9892684, height_m: 6.5}
- {type: lidar, name: lidar_9, lon_deg: -31.2012526, lat_deg: 13.9895334, height_m: 7.2}
- {type: lidar, name: lidar_10, lon_deg: -31.2017626, lat_deg: 13.9898231, height_m: 5.7}
- {type: lidar, name: lidar_11, lon_deg: -31.2016187, lat_deg: 13.9894388, height_m: 7.5}
- {type: lidar, name: lidar_12, lon_deg: -31.2012532, lat_deg: 13.9893326, height_m: 5.3}
