# Generated site 41 (seed 1): estuary harbour, coast facing 216 deg, 11 camera(s) and 7 LiDAR(s) (4 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-041
description: 'Generated site 41 (seed 1): estuary harbour, coast facing 216 deg, 11 camera(s) and 7 LiDAR(s) (4
  cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -52.2587107, lat_deg: 6.5886709}
land_file: gen-s1-041_land.geojson
domain: {lon_min_deg: -52.2690338, lat_min_deg: 6.5806357, lon_max_deg: -52.2483872, lat_max_deg: 6.5967059}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 158.1
    points:
    - [-52.2601051, 6.5889253]
    - [-52.2345934, 6.6243211]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -52.2612111, lat_deg: 6.5930243, height_m: 29.3, yaw_deg: 194.6, pitch_deg: 7.1,
  fx_px: 1884.9, fy_px: 1884.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -52.2607076, lat_deg: 6.5931734, height_m: 27.7, yaw_deg: 213.0, pitch_deg: 6.2,
  fx_px: 1614.1, fy_px: 1614.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -52.261082, lat_deg: 6.5925552, height_m: 27.6, yaw_deg: 190.9, pitch_deg: 6.2,
  fx_px: 2309.3, fy_px: 2309.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -52.2608252, lat_deg: 6.5928239, height_m: 31.7, yaw_deg: 189.4, pitch_deg: 6.4,
  fx_px: 1554.8, fy_px: 1554.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -52.2548102, lat_deg: 6.5892032, height_m: 22.3, yaw_deg: 236.6, pitch_deg: 7.0,
  fx_px: 693.2, fy_px: 693.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -52.2549516, lat_deg: 6.5893111, height_m: 20.9, yaw_deg: 247.5, pitch_deg: 7.5,
  fx_px: 744.1, fy_px: 744.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -52.2541974, lat_deg: 6.5885091, height_m: 34.7, yaw_deg: 186.1, pitch_deg: 1.6,
  fx_px: 2075.2, fy_px: 2075.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -52.2619333, lat_deg: 6.5937455, height_m: 23.2, yaw_deg: 221.2, pitch_deg: 2.0,
  fx_px: 2294.7, fy_px: 2294.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -52.2612629, lat_deg: 6.5929295, height_m: 16.1, yaw_deg: 244.0, pitch_deg: 4.8,
  fx_px: 670.5, fy_px: 670.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_10, lon_deg: -52.2543754, lat_deg: 6.5887169, height_m: 19.2, yaw_deg: 217.7, pitch_deg: 1.5,
  fx_px: 1754.5, fy_px: 1754.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_11, lon_deg: -52.2595176, lat_deg: 6.5917355, height_m: 28.8, yaw_deg: 192.4, pitch_deg: 3.8,
  fx_px: 1579.2, fy_px: 1579.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -52.2586283, lat_deg: 6.5924146, height_m: 5.1}
- {type: lidar, name: lidar_2, lon_deg: -52.2593708, lat_deg: 6.5886525, height_m: 6.8}
- {type: lidar, name: lidar_3, lon_deg: -52.2605961, lat_deg: 6.5895355, height_m: 7.2}
- {type: lidar, name: lidar_4, lon_deg: -52.2572228, lat_deg: 6.5904092, height_m: 7.1}
- {type: lidar, name: lidar_5, lon_deg: -52.2569078, lat_deg: 6.5904082, height_m: 7.5}
- {type: lidar, name: lidar_6, lon_deg: -52.2555019, lat_deg: 6.5893152, height_m: 7.2}
- {type: lidar, name: lidar_7, lon_deg: -52.2550916, lat_deg: 6.5893995, height_m: 6.6}
