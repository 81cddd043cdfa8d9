# Generated site 60 (seed 2): open harbour, coast facing 187 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-060
description: 'Generated site 60 (seed 2): open harbour, coast facing 187 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 7.9260247, lat_deg: -11.3902263}
land_file: gen-s2-060_land.geojson
domain: {lon_min_deg: 7.9143269, lat_min_deg: -11.396824, lon_max_deg: 7.9377219, lat_max_deg: -11.3836282}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 216.2
    points:
    - [7.9262348, -11.3876213]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 7.9232953, lat_deg: -11.386363, height_m: 23.1, yaw_deg: 179.3, pitch_deg: 7.8,
  fx_px: 1207.6, fy_px: 1207.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 7.9290565, lat_deg: -11.3874165, height_m: 16.6, yaw_deg: 158.0, pitch_deg: 1.1,
  fx_px: 544.4, fy_px: 544.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 7.930328, lat_deg: -11.3875602, height_m: 30.6, yaw_deg: 184.7, pitch_deg: 4.9,
  fx_px: 524.9, fy_px: 524.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 7.9261679, lat_deg: -11.3881891, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: 7.9268614, lat_deg: -11.3869994, height_m: 6.6}
