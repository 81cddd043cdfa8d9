# Generated site 79 (seed 0): open harbour, coast facing 26 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-079
description: 'Generated site 79 (seed 0): open harbour, coast facing 26 deg, 2 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 141.2611688, lat_deg: 13.6280492}
land_file: gen-s0-079_land.geojson
domain: {lon_min_deg: 141.2523829, lat_min_deg: 13.6203066, lon_max_deg: 141.2699553, lat_max_deg: 13.6357914}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 257.8
    points:
    - [141.2610223, 13.6264398]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 141.2635027, lat_deg: 13.6241455, height_m: 24.4, yaw_deg: 357.6, pitch_deg: 4.8,
  fx_px: 2616.6, fy_px: 2616.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 141.2563714, lat_deg: 13.6269033, height_m: 34.8, yaw_deg: 13.6, pitch_deg: 5.7,
  fx_px: 490.5, fy_px: 490.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 141.2600431, lat_deg: 13.625725, height_m: 7.7}
