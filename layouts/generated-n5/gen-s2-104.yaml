# Generated site 104 (seed 2): open harbour, coast facing 253 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-104
description: 'Generated site 104 (seed 2): open harbour, coast facing 253 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -126.4846346, lat_deg: 25.1527207}
land_file: gen-s2-104_land.geojson
domain: {lon_min_deg: -126.4946033, lat_min_deg: 25.1443111, lon_max_deg: -126.4746646, lat_max_deg: 25.1611296}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 202.1
    points:
    - [-126.482337, 25.1563994]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -126.4818864, lat_deg: 25.1575153, height_m: 27.9, yaw_deg: 272.9, pitch_deg: 4.1,
  fx_px: 2245.9, fy_px: 2245.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -126.4816791, lat_deg: 25.1569414, height_m: 32.8, yaw_deg: 256.5, pitch_deg: 5.8,
  fx_px: 672.7, fy_px: 672.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -126.4807405, lat_deg: 25.1522119, height_m: 27.5, yaw_deg: 271.2, pitch_deg: 3.6,
  fx_px: 593.2, fy_px: 593.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -126.4828031, lat_deg: 25.1562723, height_m: 4.4}
- {type: lidar, name: lidar_2, lon_deg: -126.4815767, lat_deg: 25.1560413, height_m: 6.3}
