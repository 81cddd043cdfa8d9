# Generated site 152 (seed 2): estuary harbour, coast facing 181 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-152
description: 'Generated site 152 (seed 2): estuary harbour, coast facing 181 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 47.6447173, lat_deg: -0.4139132}
land_file: gen-s2-152_land.geojson
domain: {lon_min_deg: 47.6330765, lat_min_deg: -0.4223891, lon_max_deg: 47.6563581, lat_max_deg: -0.4054373}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 161.8
    points:
    - [47.6458564, -0.4136113]
    - [47.6469479, -0.364667]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 47.6469452, lat_deg: -0.4113805, height_m: 23.9, yaw_deg: 209.3, pitch_deg: 1.2,
  fx_px: 1212.7, fy_px: 1212.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 47.6423566, lat_deg: -0.4108076, height_m: 18.8, yaw_deg: 178.9, pitch_deg: 1.1,
  fx_px: 1686.5, fy_px: 1686.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 47.6493406, lat_deg: -0.4114147, height_m: 23.0, yaw_deg: 176.9, pitch_deg: 7.8,
  fx_px: 2435.6, fy_px: 2435.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 47.6466445, lat_deg: -0.413421, height_m: 4.0}
- {type: lidar, name: lidar_2, lon_deg: 47.6450633, lat_deg: -0.410155, height_m: 5.0}
