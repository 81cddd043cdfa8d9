# Generated site 50 (seed 1): open harbour, coast facing 245 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-050
description: 'Generated site 50 (seed 1): open harbour, coast facing 245 deg, 5 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 54.3380826, lat_deg: 56.4581771}
land_file: gen-s1-050_land.geojson
domain: {lon_min_deg: 54.3229021, lat_min_deg: 56.4509848, lon_max_deg: 54.3532689, lat_max_deg: 56.4653675}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 269.1
    points:
    - [54.3392591, 56.4561995]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 54.3365097, lat_deg: 56.4633239, height_m: 22.0, yaw_deg: 268.1, pitch_deg: 7.6,
  fx_px: 494.7, fy_px: 494.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 54.3363978, lat_deg: 56.4632185, height_m: 20.2, yaw_deg: 257.9, pitch_deg: 7.1,
  fx_px: 475.5, fy_px: 475.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 54.3425958, lat_deg: 56.454982, height_m: 17.2, yaw_deg: 213.1, pitch_deg: 3.3,
  fx_px: 623.6, fy_px: 623.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 54.3363389, lat_deg: 56.4636513, height_m: 33.2, yaw_deg: 264.5, pitch_deg: 2.7,
  fx_px: 610.2, fy_px: 610.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 54.3367535, lat_deg: 56.4631192, height_m: 31.9, yaw_deg: 253.1, pitch_deg: 4.4,
  fx_px: 1479.9, fy_px: 1479.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 54.3375527, lat_deg: 56.455758, height_m: 5.9}
- {type: lidar, name: lidar_2, lon_deg: 54.3415685, lat_deg: 56.4562022, height_m: 7.7}
