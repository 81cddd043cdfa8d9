# Generated site 149 (seed 2): open harbour, coast facing 166 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-149
description: 'Generated site 149 (seed 2): open harbour, coast facing 166 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -2.1229837, lat_deg: 0.5162568}
land_file: gen-s2-149_land.geojson
domain: {lon_min_deg: -2.1328092, lat_min_deg: 0.5086457, lon_max_deg: -2.1131583, lat_max_deg: 0.5238678}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 273.4
    points:
    - [-2.1220497, 0.5178981]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 520.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -2.1192108, lat_deg: 0.5198378, height_m: 10.5, yaw_deg: 161.3, pitch_deg: 5.1,
  fx_px: 726.2, fy_px: 726.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -2.1188812, lat_deg: 0.5199365, height_m: 8.5, yaw_deg: 164.7, pitch_deg: 7.8,
  fx_px: 618.1, fy_px: 618.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -2.1224778, lat_deg: 0.5191774, height_m: 27.8, yaw_deg: 163.9, pitch_deg: 2.4,
  fx_px: 1615.1, fy_px: 1615.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -2.1218109, lat_deg: 0.5191988, height_m: 5.3}
- {type: lidar, name: lidar_2, lon_deg: -2.1217927, lat_deg: 0.5168406, height_m: 7.9}
