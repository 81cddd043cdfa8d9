# Generated site 43 (seed 2): basin harbour, coast facing 229 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-043
description: 'Generated site 43 (seed 2): basin harbour, coast facing 229 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 166.2587025, lat_deg: -13.7849397}
land_file: gen-s2-043_land.geojson
domain: {lon_min_deg: 166.2469741, lat_min_deg: -13.7927033, lon_max_deg: 166.2704301, lat_max_deg: -13.7771755}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 292.1
    points:
    - [166.2559857, -13.782515]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 166.2578298, lat_deg: -13.7817312, height_m: 23.5, yaw_deg: 208.7, pitch_deg: 6.2,
  fx_px: 479.2, fy_px: 479.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 166.255858, lat_deg: -13.7783156, height_m: 12.4, yaw_deg: 206.1, pitch_deg: 4.0,
  fx_px: 1361.7, fy_px: 1361.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 166.2615434, lat_deg: -13.7853992, height_m: 33.5, yaw_deg: 216.0, pitch_deg: 7.1,
  fx_px: 1521.3, fy_px: 1521.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 166.2548363, lat_deg: -13.7843389, height_m: 7.8}
- {type: lidar, name: lidar_2, lon_deg: 166.2552658, lat_deg: -13.7847739, height_m: 6.6}
