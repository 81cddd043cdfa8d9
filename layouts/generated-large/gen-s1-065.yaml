# Generated site 65 (seed 1): basin harbour, coast facing 295 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-065
description: 'Generated site 65 (seed 1): basin harbour, coast facing 295 deg, 4 camera(s) and 1 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 97.6749792, lat_deg: 10.2232733}
land_file: gen-s1-065_land.geojson
domain: {lon_min_deg: 97.6662936, lat_min_deg: 10.2153287, lon_max_deg: 97.6836651, lat_max_deg: 10.2312176}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 264.5
    points:
    - [97.6767888, 10.2216319]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 580.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 97.6806388, lat_deg: 10.2270069, height_m: 19.0, yaw_deg: 308.4, pitch_deg: 4.5,
  fx_px: 556.8, fy_px: 556.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 97.6803485, lat_deg: 10.2265514, height_m: 19.1, yaw_deg: 327.3, pitch_deg: 4.4,
  fx_px: 586.7, fy_px: 586.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 97.6806383, lat_deg: 10.2271516, height_m: 28.9, yaw_deg: 310.3, pitch_deg: 6.4,
  fx_px: 594.0, fy_px: 594.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 97.6759951, lat_deg: 10.2175777, height_m: 26.4, yaw_deg: 288.7, pitch_deg: 3.3,
  fx_px: 592.3, fy_px: 592.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 97.6748654, lat_deg: 10.2208563, height_m: 5.1}
