# Generated site 28 (seed 1): estuary harbour, coast facing 125 deg, 19 camera(s) and 9 LiDAR(s) (5 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-028
description: 'Generated site 28 (seed 1): estuary harbour, coast facing 125 deg, 19 camera(s) and 9 LiDAR(s) (5
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 54.4146609, lat_deg: 41.1794949}
land_file: gen-s1-028_land.geojson
domain: {lon_min_deg: 54.4003698, lat_min_deg: 41.1715248, lon_max_deg: 54.4289555, lat_max_deg: 41.1874633}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 155.3
    points:
    - [54.4118337, 41.1764239]
    - [54.3633007, 41.2021616]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 54.4172921, lat_deg: 41.1858589, height_m: 33.5, yaw_deg: 92.2, pitch_deg: 7.5,
  fx_px: 600.0, fy_px: 600.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 54.4170168, lat_deg: 41.185804, height_m: 31.3, yaw_deg: 98.8, pitch_deg: 6.9,
  fx_px: 571.7, fy_px: 571.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 54.415141, lat_deg: 41.18278, height_m: 26.1, yaw_deg: 143.9, pitch_deg: 5.8,
  fx_px: 728.6, fy_px: 728.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 54.4149836, lat_deg: 41.1826142, height_m: 28.7, yaw_deg: 149.9, pitch_deg: 5.0,
  fx_px: 1213.1, fy_px: 1213.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 54.4116575, lat_deg: 41.1799602, height_m: 23.0, yaw_deg: 158.2, pitch_deg: 2.5,
  fx_px: 748.9, fy_px: 748.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 54.4113273, lat_deg: 41.1802635, height_m: 20.0, yaw_deg: 150.1, pitch_deg: 1.6,
  fx_px: 724.3, fy_px: 724.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 54.4114142, lat_deg: 41.1800268, height_m: 22.1, yaw_deg: 152.6, pitch_deg: 3.2,
  fx_px: 1312.7, fy_px: 1312.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 54.4121333, lat_deg: 41.1801849, height_m: 11.2, yaw_deg: 104.6, pitch_deg: 5.8,
  fx_px: 638.5, fy_px: 638.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: 54.4119631, lat_deg: 41.1805295, height_m: 9.0, yaw_deg: 110.8, pitch_deg: 6.7,
  fx_px: 749.9, fy_px: 749.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: 54.4119009, lat_deg: 41.1808086, height_m: 12.9, yaw_deg: 100.5, pitch_deg: 6.8,
  fx_px: 672.9, fy_px: 672.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: 54.414486, lat_deg: 41.1821353, height_m: 15.2, yaw_deg: 148.8, pitch_deg: 1.9,
  fx_px: 2368.8, fy_px: 2368.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_12, lon_deg: 54.4108357, lat_deg: 41.1791206, height_m: 22.5, yaw_deg: 150.1, pitch_deg: 1.4,
  fx_px: 1406.8, fy_px: 1406.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_13, lon_deg: 54.4152206, lat_deg: 41.1830524, height_m: 10.4, yaw_deg: 149.5, pitch_deg: 6.2,
  fx_px: 1468.3, fy_px: 1468.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_14, lon_deg: 54.4141116, lat_deg: 41.1819197, height_m: 34.4, yaw_deg: 150.4, pitch_deg: 3.5,
  fx_px: 613.4, fy_px: 613.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_15, lon_deg: 54.4089631, lat_deg: 41.1758884, height_m: 24.6, yaw_deg: 91.3, pitch_deg: 2.9,
  fx_px: 1489.1, fy_px: 1489.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_16, lon_deg: 54.4091975, lat_deg: 41.1762875, height_m: 11.4, yaw_deg: 99.5, pitch_deg: 4.4,
  fx_px: 1397.2, fy_px: 1397.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_17, lon_deg: 54.4154122, lat_deg: 41.1836617, height_m: 21.9, yaw_deg: 92.0, pitch_deg: 7.2,
  fx_px: 2620.9, fy_px: 2620.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_18, lon_deg: 54.4146275, lat_deg: 41.1822114, height_m: 29.9, yaw_deg: 120.8, pitch_deg: 4.8,
  fx_px: 636.9, fy_px: 636.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_19, lon_deg: 54.4082876, lat_deg: 41.1751283, height_m: 21.6, yaw_deg: 154.5, pitch_deg: 2.4,
  fx_px: 1282.3, fy_px: 1282.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 54.4121645, lat_deg: 41.1771401, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: 54.4080193, lat_deg: 41.1774551, height_m: 6.4}
- {type: lidar, name: lidar_3, lon_deg: 54.4077772, lat_deg: 41.1771276, height_m: 7.1}
- {type: lidar, name: lidar_4, lon_deg: 54.4081757, lat_deg: 41.1774735, height_m: 7.3}
- {type: lidar, name: lidar_5, lon_deg: 54.4075795, lat_deg: 41.1772616, height_m: 5.9}
- {type: lidar, name: lidar_6, lon_deg: 54.4110543, lat_deg: 41.1759459, height_m: 7.3}
- {type: lidar, name: lidar_7, lon_deg: 54.4094377, lat_deg: 41.1763757, height_m: 7.5}
- {type: lidar, name: lidar_8, lon_deg: 54.4124428, lat_deg: 41.1803362, height_m: 6.0}
- {type: lidar, name: lidar_9, lon_deg: 54.4094914, lat_deg: 41.176589, height_m: 7.3}
