# Generated site 100 (seed 2): basin harbour, coast facing 277 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-100
description: 'Generated site 100 (seed 2): basin harbour, coast facing 277 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -68.9305064, lat_deg: -28.4899643}
land_file: gen-s2-100_land.geojson
domain: {lon_min_deg: -68.9414527, lat_min_deg: -28.4988652, lon_max_deg: -68.919562, lat_max_deg: -28.4810624}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 271.7
    points:
    - [-68.9310539, -28.4919534]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -68.9295555, lat_deg: -28.4922902, height_m: 22.5, yaw_deg: 260.9, pitch_deg: 3.0,
  fx_px: 2433.8, fy_px: 2433.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -68.9298623, lat_deg: -28.4962818, height_m: 24.1, yaw_deg: 249.3, pitch_deg: 3.2,
  fx_px: 483.3, fy_px: 483.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -68.9285275, lat_deg: -28.488438, height_m: 30.7, yaw_deg: 288.4, pitch_deg: 1.7,
  fx_px: 751.0, fy_px: 751.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -68.9329189, lat_deg: -28.4928485, height_m: 6.3}
- {type: lidar, name: lidar_2, lon_deg: -68.9329371, lat_deg: -28.4932737, height_m: 4.7}
