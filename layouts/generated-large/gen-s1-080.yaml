# Generated site 80 (seed 1): open harbour, coast facing 334 deg, 9 camera(s) and 4 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-080
description: 'Generated site 80 (seed 1): open harbour, coast facing 334 deg, 9 camera(s) and 4 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -93.7828412, lat_deg: -12.535343}
land_file: gen-s1-080_land.geojson
domain: {lon_min_deg: -93.7947443, lat_min_deg: -12.5433983, lon_max_deg: -93.7709389, lat_max_deg: -12.5272872}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 256.9
    points:
    - [-93.7813773, -12.5378952]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -93.7839834, lat_deg: -12.5396482, height_m: 21.9, yaw_deg: 7.8, pitch_deg: 4.9,
  fx_px: 554.1, fy_px: 554.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -93.7837299, lat_deg: -12.5397924, height_m: 24.5, yaw_deg: 5.0, pitch_deg: 5.4,
  fx_px: 633.1, fy_px: 633.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -93.783712, lat_deg: -12.5394793, height_m: 20.9, yaw_deg: 1.2, pitch_deg: 5.1,
  fx_px: 527.7, fy_px: 527.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -93.7860869, lat_deg: -12.5407759, height_m: 20.4, yaw_deg: 351.6, pitch_deg: 7.8,
  fx_px: 547.5, fy_px: 547.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -93.7789978, lat_deg: -12.5379759, height_m: 34.2, yaw_deg: 304.0, pitch_deg: 3.6,
  fx_px: 1623.0, fy_px: 1623.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -93.7767366, lat_deg: -12.5369094, height_m: 13.6, yaw_deg: 301.3, pitch_deg: 2.0,
  fx_px: 598.2, fy_px: 598.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -93.77751, lat_deg: -12.5373964, height_m: 15.9, yaw_deg: 305.8, pitch_deg: 5.8,
  fx_px: 1691.8, fy_px: 1691.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -93.7813101, lat_deg: -12.5390089, height_m: 27.5, yaw_deg: 0.9, pitch_deg: 4.6,
  fx_px: 509.4, fy_px: 509.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -93.7817792, lat_deg: -12.5390083, height_m: 33.0, yaw_deg: 323.5, pitch_deg: 4.9,
  fx_px: 663.4, fy_px: 663.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -93.7814051, lat_deg: -12.5390827, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -93.7819243, lat_deg: -12.5389867, height_m: 4.3}
- {type: lidar, name: lidar_3, lon_deg: -93.7817941, lat_deg: -12.53705, height_m: 5.9}
- {type: lidar, name: lidar_4, lon_deg: -93.7836552, lat_deg: -12.5394421, height_m: 5.2}
