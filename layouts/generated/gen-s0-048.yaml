# Generated site 48 (seed 0): basin harbour, coast facing 299 deg, 7 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-048
description: 'Generated site 48 (seed 0): basin harbour, coast facing 299 deg, 7 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -18.7568274, lat_deg: -42.4837126}
land_file: gen-s0-048_land.geojson
domain: {lon_min_deg: -18.7678694, lat_min_deg: -42.4919281, lon_max_deg: -18.7457883, lat_max_deg: -42.4754961}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 315.6
    points:
    - [-18.7575886, -42.485315]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 370.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -18.7544079, lat_deg: -42.4834363, height_m: 18.4, yaw_deg: 287.5, pitch_deg: 6.8,
  fx_px: 700.4, fy_px: 700.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -18.7542579, lat_deg: -42.4830064, height_m: 17.2, yaw_deg: 326.2, pitch_deg: 4.3,
  fx_px: 1941.7, fy_px: 1941.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -18.7563895, lat_deg: -42.4869424, height_m: 30.4, yaw_deg: 279.7, pitch_deg: 3.4,
  fx_px: 640.7, fy_px: 640.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -18.7515623, lat_deg: -42.4803873, height_m: 29.1, yaw_deg: 301.6, pitch_deg: 1.6,
  fx_px: 575.0, fy_px: 575.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -18.7578435, lat_deg: -42.4887019, height_m: 10.0, yaw_deg: 310.6, pitch_deg: 2.6,
  fx_px: 545.2, fy_px: 545.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -18.7576572, lat_deg: -42.4884651, height_m: 26.6, yaw_deg: 322.0, pitch_deg: 5.5,
  fx_px: 1381.0, fy_px: 1381.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -18.7588187, lat_deg: -42.4899448, height_m: 20.1, yaw_deg: 322.7, pitch_deg: 4.4,
  fx_px: 2407.4, fy_px: 2407.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -18.7609013, lat_deg: -42.4859321, height_m: 4.9}
