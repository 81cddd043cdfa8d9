# Generated site 24 (seed 1): basin harbour, coast facing 303 deg, 10 camera(s) and 6 LiDAR(s) (3 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-024
description: 'Generated site 24 (seed 1): basin harbour, coast facing 303 deg, 10 camera(s) and 6 LiDAR(s) (3 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -130.4388348, lat_deg: -0.6828773}
land_file: gen-s1-024_land.geojson
domain: {lon_min_deg: -130.4482864, lat_min_deg: -0.6893154, lon_max_deg: -130.4293832, lat_max_deg: -0.6764391}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 300.8
    points:
    - [-130.4378579, -0.6849491]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -130.437158, lat_deg: -0.6865801, height_m: 13.8, yaw_deg: 275.0, pitch_deg: 1.4,
  fx_px: 689.7, fy_px: 689.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -130.4371064, lat_deg: -0.6871241, height_m: 12.5, yaw_deg: 277.7, pitch_deg: 1.0,
  fx_px: 741.6, fy_px: 741.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -130.4373986, lat_deg: -0.6878789, height_m: 28.6, yaw_deg: 318.9, pitch_deg: 1.2,
  fx_px: 1640.1, fy_px: 1640.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -130.4374577, lat_deg: -0.68811, height_m: 25.7, yaw_deg: 303.5, pitch_deg: 1.0,
  fx_px: 1787.4, fy_px: 1787.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -130.4374022, lat_deg: -0.6878796, height_m: 28.9, yaw_deg: 324.3, pitch_deg: 1.0,
  fx_px: 1620.0, fy_px: 1620.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -130.4357588, lat_deg: -0.684231, height_m: 24.8, yaw_deg: 317.0, pitch_deg: 6.5,
  fx_px: 1747.8, fy_px: 1747.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -130.4367735, lat_deg: -0.68516, height_m: 8.6, yaw_deg: 333.2, pitch_deg: 5.6,
  fx_px: 2376.0, fy_px: 2376.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -130.4353296, lat_deg: -0.683844, height_m: 19.3, yaw_deg: 286.5, pitch_deg: 7.0,
  fx_px: 1373.6, fy_px: 1373.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -130.4346017, lat_deg: -0.6831963, height_m: 16.2, yaw_deg: 281.0, pitch_deg: 7.3,
  fx_px: 622.0, fy_px: 622.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -130.4343998, lat_deg: -0.6828982, height_m: 23.1, yaw_deg: 337.5, pitch_deg: 1.0,
  fx_px: 1503.2, fy_px: 1503.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -130.4396879, lat_deg: -0.6853706, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: -130.4399821, lat_deg: -0.6858985, height_m: 4.8}
- {type: lidar, name: lidar_3, lon_deg: -130.4372753, lat_deg: -0.6867784, height_m: 4.3}
- {type: lidar, name: lidar_4, lon_deg: -130.4367828, lat_deg: -0.6864834, height_m: 4.3}
- {type: lidar, name: lidar_5, lon_deg: -130.4369518, lat_deg: -0.6863878, height_m: 4.3}
- {type: lidar, name: lidar_6, lon_deg: -130.4378963, lat_deg: -0.6883925, height_m: 4.0}
