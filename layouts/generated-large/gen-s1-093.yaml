# Generated site 93 (seed 1): basin harbour, coast facing 181 deg, 8 camera(s) and 4 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-093
description: 'Generated site 93 (seed 1): basin harbour, coast facing 181 deg, 8 camera(s) and 4 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 140.773995, lat_deg: -46.0404022}
land_file: gen-s1-093_land.geojson
domain: {lon_min_deg: 140.7612685, lat_min_deg: -46.0482986, lon_max_deg: 140.7867179, lat_max_deg: -46.0325044}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 249.6
    points:
    - [140.7743148, -46.0395502]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 140.7822766, lat_deg: -46.0378739, height_m: 19.5, yaw_deg: 212.7, pitch_deg: 2.6,
  fx_px: 682.4, fy_px: 682.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 140.7826082, lat_deg: -46.0377722, height_m: 17.6, yaw_deg: 209.8, pitch_deg: 1.7,
  fx_px: 707.1, fy_px: 707.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 140.7822713, lat_deg: -46.037734, height_m: 20.7, yaw_deg: 210.7, pitch_deg: 2.9,
  fx_px: 592.9, fy_px: 592.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 140.7800206, lat_deg: -46.0379364, height_m: 34.6, yaw_deg: 160.8, pitch_deg: 2.6,
  fx_px: 666.3, fy_px: 666.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 140.7747438, lat_deg: -46.0381953, height_m: 28.0, yaw_deg: 197.1, pitch_deg: 6.4,
  fx_px: 463.3, fy_px: 463.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 140.775988, lat_deg: -46.0381695, height_m: 20.0, yaw_deg: 190.8, pitch_deg: 3.9,
  fx_px: 466.3, fy_px: 466.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: 140.7714161, lat_deg: -46.0380034, height_m: 20.2, yaw_deg: 163.1, pitch_deg: 1.6,
  fx_px: 2574.9, fy_px: 2574.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: 140.7752442, lat_deg: -46.0381418, height_m: 19.9, yaw_deg: 190.7, pitch_deg: 6.7,
  fx_px: 1824.2, fy_px: 1824.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 140.7761728, lat_deg: -46.0409809, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: 140.775284, lat_deg: -46.0410091, height_m: 4.2}
- {type: lidar, name: lidar_3, lon_deg: 140.7700973, lat_deg: -46.0382348, height_m: 6.6}
- {type: lidar, name: lidar_4, lon_deg: 140.7703398, lat_deg: -46.0381353, height_m: 5.8}
