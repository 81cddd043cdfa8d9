# Generated site 21 (seed 0): open harbour, coast facing 236 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-021
description: 'Generated site 21 (seed 0): open harbour, coast facing 236 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 160.2386108, lat_deg: -43.0660064}
land_file: gen-s0-021_land.geojson
domain: {lon_min_deg: 160.224389, lat_min_deg: -43.0745536, lon_max_deg: 160.2528285, lat_max_deg: -43.0574575}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 215.7
    points:
    - [160.2428045, -43.0640232]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 160.2483073, lat_deg: -43.0682796, height_m: 31.1, yaw_deg: 213.5, pitch_deg: 6.6,
  fx_px: 1503.1, fy_px: 1503.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 160.2474995, lat_deg: -43.0667692, height_m: 21.9, yaw_deg: 220.3, pitch_deg: 4.5,
  fx_px: 1270.8, fy_px: 1270.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 160.2392662, lat_deg: -43.0581458, height_m: 27.9, yaw_deg: 221.3, pitch_deg: 3.5,
  fx_px: 1904.4, fy_px: 1904.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 160.2391634, lat_deg: -43.0582148, height_m: 13.3, yaw_deg: 261.6, pitch_deg: 2.8,
  fx_px: 547.3, fy_px: 547.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 160.2421687, lat_deg: -43.0643419, height_m: 6.6}
