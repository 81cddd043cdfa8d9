# Generated site 198 (seed 2): basin harbour, coast facing 16 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-198
description: 'Generated site 198 (seed 2): basin harbour, coast facing 16 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 87.9770936, lat_deg: 15.2271657}
land_file: gen-s2-198_land.geojson
domain: {lon_min_deg: 87.9668806, lat_min_deg: 15.2206367, lon_max_deg: 87.9873073, lat_max_deg: 15.2336943}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 232.3
    points:
    - [87.9760188, 15.2252909]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 87.9790525, lat_deg: 15.2239857, height_m: 30.2, yaw_deg: 44.0, pitch_deg: 6.3,
  fx_px: 1718.5, fy_px: 1718.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 87.9737888, lat_deg: 15.2256528, height_m: 16.1, yaw_deg: 15.1, pitch_deg: 5.7,
  fx_px: 450.1, fy_px: 450.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 87.9722558, lat_deg: 15.2264242, height_m: 9.0, yaw_deg: 15.9, pitch_deg: 1.8,
  fx_px: 500.5, fy_px: 500.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 87.975614, lat_deg: 15.2267958, height_m: 7.1}
- {type: lidar, name: lidar_2, lon_deg: 87.9751867, lat_deg: 15.2268766, height_m: 4.4}
