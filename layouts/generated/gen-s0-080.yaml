# Generated site 80 (seed 0): basin harbour, coast facing 143 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-080
description: 'Generated site 80 (seed 0): basin harbour, coast facing 143 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -140.8415379, lat_deg: 55.3496709}
land_file: gen-s0-080_land.geojson
domain: {lon_min_deg: -140.8570873, lat_min_deg: 55.3425313, lon_max_deg: -140.8259829, lat_max_deg: 55.3568085}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 277.2
    points:
    - [-140.8462503, 55.3487839]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -140.8361564, lat_deg: 55.3553957, height_m: 29.7, yaw_deg: 117.8, pitch_deg: 1.2,
  fx_px: 1847.8, fy_px: 1847.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -140.8518968, lat_deg: 55.3477796, height_m: 28.8, yaw_deg: 109.2, pitch_deg: 5.1,
  fx_px: 1558.6, fy_px: 1558.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -140.8509976, lat_deg: 55.3484688, height_m: 28.8, yaw_deg: 156.5, pitch_deg: 1.7,
  fx_px: 1268.6, fy_px: 1268.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -140.8378576, lat_deg: 55.3545112, height_m: 8.5, yaw_deg: 128.2, pitch_deg: 2.3,
  fx_px: 1190.6, fy_px: 1190.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -140.8387373, lat_deg: 55.3540522, height_m: 14.8, yaw_deg: 137.8, pitch_deg: 2.7,
  fx_px: 1314.5, fy_px: 1314.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -140.8433146, lat_deg: 55.3477286, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -140.8425674, lat_deg: 55.3480962, height_m: 6.7}
