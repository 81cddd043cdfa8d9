# Generated site 87 (seed 1): open harbour, coast facing 106 deg, 7 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-087
description: 'Generated site 87 (seed 1): open harbour, coast facing 106 deg, 7 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -133.0414675, lat_deg: -30.06992}
land_file: gen-s1-087_land.geojson
domain: {lon_min_deg: -133.0536966, lat_min_deg: -30.0788825, lon_max_deg: -133.0292407, lat_max_deg: -30.0609565}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 263.5
    points:
    - [-133.04458, -30.070886]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -133.0457035, lat_deg: -30.0704058, height_m: 26.9, yaw_deg: 105.3, pitch_deg: 2.6,
  fx_px: 1222.8, fy_px: 1222.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -133.0458525, lat_deg: -30.0705809, height_m: 29.0, yaw_deg: 118.4, pitch_deg: 2.6,
  fx_px: 1169.6, fy_px: 1169.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -133.0457141, lat_deg: -30.0702102, height_m: 24.4, yaw_deg: 90.2, pitch_deg: 2.1,
  fx_px: 1449.8, fy_px: 1449.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -133.0459858, lat_deg: -30.0707464, height_m: 26.0, yaw_deg: 103.3, pitch_deg: 2.1,
  fx_px: 694.4, fy_px: 694.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -133.0450857, lat_deg: -30.067149, height_m: 27.7, yaw_deg: 81.5, pitch_deg: 5.3,
  fx_px: 2234.2, fy_px: 2234.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -133.0475539, lat_deg: -30.0748543, height_m: 14.6, yaw_deg: 119.9, pitch_deg: 5.8,
  fx_px: 646.6, fy_px: 646.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -133.0450279, lat_deg: -30.0669916, height_m: 25.8, yaw_deg: 87.4, pitch_deg: 4.5,
  fx_px: 2189.8, fy_px: 2189.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -133.0456333, lat_deg: -30.0700521, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: -133.0434803, lat_deg: -30.0711675, height_m: 4.1}
