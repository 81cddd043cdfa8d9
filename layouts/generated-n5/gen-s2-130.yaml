# Generated site 130 (seed 2): estuary harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-130
description: 'Generated site 130 (seed 2): estuary harbour, coast facing 355 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -26.9197231, lat_deg: 0.0087569}
land_file: gen-s2-130_land.geojson
domain: {lon_min_deg: -26.9278279, lat_min_deg: 0.0003865, lon_max_deg: -26.9116182, lat_max_deg: 0.0171273}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 168.4
    points:
    - [-26.9204908, 0.0089637]
    - [-26.9175838, -0.0266621]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -26.9223999, lat_deg: 0.006554, height_m: 12.6, yaw_deg: 11.0, pitch_deg: 2.6,
  fx_px: 1569.7, fy_px: 1569.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -26.9138148, lat_deg: 0.0062087, height_m: 11.4, yaw_deg: 342.2, pitch_deg: 1.6,
  fx_px: 1685.9, fy_px: 1685.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -26.9151027, lat_deg: 0.0063009, height_m: 24.8, yaw_deg: 334.3, pitch_deg: 7.0,
  fx_px: 1324.8, fy_px: 1324.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -26.9192708, lat_deg: 0.0054316, height_m: 4.7}
- {type: lidar, name: lidar_2, lon_deg: -26.9213249, lat_deg: 0.008686, height_m: 4.2}
