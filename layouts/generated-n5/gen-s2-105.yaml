# Generated site 105 (seed 2): basin harbour, coast facing 177 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-105
description: 'Generated site 105 (seed 2): basin harbour, coast facing 177 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -64.8260845, lat_deg: -35.2665327}
land_file: gen-s2-105_land.geojson
domain: {lon_min_deg: -64.8365731, lat_min_deg: -35.274224, lon_max_deg: -64.8155978, lat_max_deg: -35.2588404}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 310.1
    points:
    - [-64.8273708, -35.2659461]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -64.8242756, lat_deg: -35.2633728, height_m: 30.1, yaw_deg: 153.1, pitch_deg: 7.3,
  fx_px: 1604.0, fy_px: 1604.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -64.8310404, lat_deg: -35.2641704, height_m: 18.6, yaw_deg: 169.3, pitch_deg: 4.8,
  fx_px: 2141.4, fy_px: 2141.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -64.8282767, lat_deg: -35.2641478, height_m: 21.2, yaw_deg: 177.4, pitch_deg: 5.2,
  fx_px: 465.8, fy_px: 465.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -64.825994, lat_deg: -35.267877, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -64.8253433, lat_deg: -35.2678117, height_m: 5.7}
