# Generated site 192 (seed 0): basin harbour, coast facing 130 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-192
description: 'Generated site 192 (seed 0): basin harbour, coast facing 130 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 125.5726863, lat_deg: -41.5147919}
land_file: gen-s0-192_land.geojson
domain: {lon_min_deg: 125.5613206, lat_min_deg: -41.5239881, lon_max_deg: 125.5840489, lat_max_deg: -41.5055945}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 270.4
    points:
    - [125.5728798, -41.5110418]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 125.5707214, lat_deg: -41.5108594, height_m: 10.4, yaw_deg: 150.2, pitch_deg: 1.1,
  fx_px: 1437.9, fy_px: 1437.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 125.5735006, lat_deg: -41.5083795, height_m: 21.4, yaw_deg: 147.6, pitch_deg: 7.2,
  fx_px: 475.3, fy_px: 475.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 125.568475, lat_deg: -41.5131929, height_m: 13.4, yaw_deg: 146.5, pitch_deg: 4.9,
  fx_px: 757.4, fy_px: 757.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 125.5730907, lat_deg: -41.5084926, height_m: 15.7, yaw_deg: 140.8, pitch_deg: 1.1,
  fx_px: 601.6, fy_px: 601.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 125.5682798, lat_deg: -41.5133061, height_m: 11.4, yaw_deg: 154.1, pitch_deg: 5.5,
  fx_px: 2511.8, fy_px: 2511.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 125.5711737, lat_deg: -41.5102911, height_m: 25.9, yaw_deg: 98.0, pitch_deg: 4.7,
  fx_px: 532.2, fy_px: 532.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 125.5756739, lat_deg: -41.5108559, height_m: 5.7}
