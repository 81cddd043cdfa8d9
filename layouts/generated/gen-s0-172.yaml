# Generated site 172 (seed 0): open harbour, coast facing 153 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-172
description: 'Generated site 172 (seed 0): open harbour, coast facing 153 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -66.918408, lat_deg: -35.8229425}
land_file: gen-s0-172_land.geojson
domain: {lon_min_deg: -66.9295829, lat_min_deg: -35.8319017, lon_max_deg: -66.9072356, lat_max_deg: -35.8139822}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 232.1
    points:
    - [-66.924618, -35.8205314]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -66.928024, lat_deg: -35.8209369, height_m: 12.9, yaw_deg: 185.3, pitch_deg: 5.9,
  fx_px: 686.5, fy_px: 686.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -66.9280951, lat_deg: -35.8209971, height_m: 15.3, yaw_deg: 171.2, pitch_deg: 3.6,
  fx_px: 594.4, fy_px: 594.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -66.9247874, lat_deg: -35.8195654, height_m: 19.5, yaw_deg: 175.0, pitch_deg: 4.4,
  fx_px: 1805.4, fy_px: 1805.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -66.9182898, lat_deg: -35.817778, height_m: 14.9, yaw_deg: 180.2, pitch_deg: 5.1,
  fx_px: 561.0, fy_px: 561.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -66.9149728, lat_deg: -35.8160114, height_m: 19.4, yaw_deg: 173.1, pitch_deg: 7.3,
  fx_px: 587.3, fy_px: 587.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -66.9242139, lat_deg: -35.8211639, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: -66.9244995, lat_deg: -35.8195453, height_m: 5.3}
