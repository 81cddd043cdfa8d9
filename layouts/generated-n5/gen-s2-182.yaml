# Generated site 182 (seed 2): open harbour, coast facing 319 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-182
description: 'Generated site 182 (seed 2): open harbour, coast facing 319 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -55.9191369, lat_deg: -15.0618568}
land_file: gen-s2-182_land.geojson
domain: {lon_min_deg: -55.9303744, lat_min_deg: -15.0683716, lon_max_deg: -55.9079, lat_max_deg: -15.0553414}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 212.4
    points:
    - [-55.9151981, -15.0631916]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -55.9160882, lat_deg: -15.0645931, height_m: 17.2, yaw_deg: 327.4, pitch_deg: 4.2,
  fx_px: 1327.0, fy_px: 1327.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -55.9148901, lat_deg: -15.0638193, height_m: 10.4, yaw_deg: 301.9, pitch_deg: 1.5,
  fx_px: 2333.3, fy_px: 2333.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -55.9157778, lat_deg: -15.0644172, height_m: 12.1, yaw_deg: 314.6, pitch_deg: 4.1,
  fx_px: 2413.2, fy_px: 2413.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -55.9151806, lat_deg: -15.0640415, height_m: 7.6}
- {type: lidar, name: lidar_2, lon_deg: -55.9155591, lat_deg: -15.0627847, height_m: 6.4}
