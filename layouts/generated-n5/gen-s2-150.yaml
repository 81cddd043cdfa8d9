# Generated site 150 (seed 2): basin harbour, coast facing 252 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-150
description: 'Generated site 150 (seed 2): basin harbour, coast facing 252 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -60.9690778, lat_deg: -51.8226731}
land_file: gen-s2-150_land.geojson
domain: {lon_min_deg: -60.9858585, lat_min_deg: -51.8289668, lon_max_deg: -60.9523018, lat_max_deg: -51.8163769}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 278.2
    points:
    - [-60.9672045, -51.8232465]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -60.9681799, lat_deg: -51.8175684, height_m: 16.7, yaw_deg: 240.3, pitch_deg: 2.7,
  fx_px: 581.3, fy_px: 581.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -60.9637201, lat_deg: -51.8244436, height_m: 10.5, yaw_deg: 224.3, pitch_deg: 5.0,
  fx_px: 1674.6, fy_px: 1674.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -60.9639069, lat_deg: -51.8241262, height_m: 17.6, yaw_deg: 220.0, pitch_deg: 5.4,
  fx_px: 1892.5, fy_px: 1892.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -60.9685351, lat_deg: -51.8248632, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -60.9682594, lat_deg: -51.8252764, height_m: 4.8}
