# Generated site 85 (seed 2): basin harbour, coast facing 276 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-085
description: 'Generated site 85 (seed 2): basin harbour, coast facing 276 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -115.8699058, lat_deg: 41.3555923}
land_file: gen-s2-085_land.geojson
domain: {lon_min_deg: -115.8810447, lat_min_deg: 41.3471623, lon_max_deg: -115.8587641, lat_max_deg: 41.3640212}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 235.2
    points:
    - [-115.8666533, 41.3523362]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -115.863806, lat_deg: 41.3579906, height_m: 21.0, yaw_deg: 299.3, pitch_deg: 4.4,
  fx_px: 1427.5, fy_px: 1427.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -115.8654956, lat_deg: 41.3533099, height_m: 29.8, yaw_deg: 283.3, pitch_deg: 3.3,
  fx_px: 1881.2, fy_px: 1881.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -115.8640912, lat_deg: 41.358789, height_m: 24.1, yaw_deg: 246.3, pitch_deg: 7.3,
  fx_px: 1268.0, fy_px: 1268.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -115.8686433, lat_deg: 41.3513184, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -115.8686307, lat_deg: 41.3517649, height_m: 7.6}
