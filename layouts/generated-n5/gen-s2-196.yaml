# Generated site 196 (seed 2): basin harbour, coast facing 144 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-196
description: 'Generated site 196 (seed 2): basin harbour, coast facing 144 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 63.27083, lat_deg: 3.5779471}
land_file: gen-s2-196_land.geojson
domain: {lon_min_deg: 63.2626895, lat_min_deg: 3.5689008, lon_max_deg: 63.2789706, lat_max_deg: 3.5869934}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 271.8
    points:
    - [63.2686553, 3.5800042]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 63.2735774, lat_deg: 3.5850877, height_m: 12.2, yaw_deg: 120.5, pitch_deg: 4.0,
  fx_px: 1739.5, fy_px: 1739.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 63.2651956, lat_deg: 3.5791112, height_m: 21.6, yaw_deg: 150.7, pitch_deg: 2.1,
  fx_px: 690.3, fy_px: 690.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 63.2740439, lat_deg: 3.5856758, height_m: 8.7, yaw_deg: 151.3, pitch_deg: 4.3,
  fx_px: 2572.6, fy_px: 2572.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 63.270226, lat_deg: 3.5788382, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: 63.2706779, lat_deg: 3.5792127, height_m: 6.5}
