# Generated site 43 (seed 0): open harbour, coast facing 315 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-043
description: 'Generated site 43 (seed 0): open harbour, coast facing 315 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 139.0387793, lat_deg: 0.2807011}
land_file: gen-s0-043_land.geojson
domain: {lon_min_deg: 139.0277896, lat_min_deg: 0.2738056, lon_max_deg: 139.049769, lat_max_deg: 0.2875966}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 231.1
    points:
    - [139.0391727, 0.2781658]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 139.0379787, lat_deg: 0.2755841, height_m: 18.5, yaw_deg: 306.6, pitch_deg: 6.3,
  fx_px: 729.2, fy_px: 729.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 139.0378256, lat_deg: 0.2756371, height_m: 11.1, yaw_deg: 321.6, pitch_deg: 6.5,
  fx_px: 1698.8, fy_px: 1698.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 139.0409232, lat_deg: 0.2790798, height_m: 16.6, yaw_deg: 290.7, pitch_deg: 6.2,
  fx_px: 738.0, fy_px: 738.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 139.038411, lat_deg: 0.2762395, height_m: 24.8, yaw_deg: 294.5, pitch_deg: 3.6,
  fx_px: 624.9, fy_px: 624.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 139.0369804, lat_deg: 0.2748772, height_m: 18.1, yaw_deg: 308.0, pitch_deg: 5.0,
  fx_px: 1583.1, fy_px: 1583.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 139.0386759, lat_deg: 0.2786649, height_m: 4.4}
