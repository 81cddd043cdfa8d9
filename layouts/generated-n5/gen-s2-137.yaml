# Generated site 137 (seed 2): open harbour, coast facing 184 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-137
description: 'Generated site 137 (seed 2): open harbour, coast facing 184 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 161.5162445, lat_deg: -10.3805869}
land_file: gen-s2-137_land.geojson
domain: {lon_min_deg: 161.504756, lat_min_deg: -10.3891327, lon_max_deg: 161.5277324, lat_max_deg: -10.3720408}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 263.7
    points:
    - [161.5141711, -10.3785361]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 161.5131147, lat_deg: -10.3774398, height_m: 10.9, yaw_deg: 213.5, pitch_deg: 4.4,
  fx_px: 2359.8, fy_px: 2359.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 161.5171486, lat_deg: -10.3779015, height_m: 13.7, yaw_deg: 168.0, pitch_deg: 1.6,
  fx_px: 1427.9, fy_px: 1427.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 161.5171194, lat_deg: -10.3779179, height_m: 31.1, yaw_deg: 202.5, pitch_deg: 7.8,
  fx_px: 1251.1, fy_px: 1251.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 161.5140976, lat_deg: -10.3795345, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: 161.5147997, lat_deg: -10.3774599, height_m: 7.7}
