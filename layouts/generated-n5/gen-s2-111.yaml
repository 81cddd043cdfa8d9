# Generated site 111 (seed 2): basin harbour, coast facing 59 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-111
description: 'Generated site 111 (seed 2): basin harbour, coast facing 59 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -149.0100561, lat_deg: -35.6416876}
land_file: gen-s2-111_land.geojson
domain: {lon_min_deg: -149.0235464, lat_min_deg: -35.6489518, lon_max_deg: -148.9965682, lat_max_deg: -35.6344219}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 247.2
    points:
    - [-149.0130083, -35.6442756]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -149.0149712, lat_deg: -35.6441392, height_m: 11.7, yaw_deg: 58.7, pitch_deg: 6.6,
  fx_px: 1331.5, fy_px: 1331.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -149.0173288, lat_deg: -35.6409956, height_m: 26.8, yaw_deg: 58.6, pitch_deg: 4.1,
  fx_px: 1281.2, fy_px: 1281.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -149.016683, lat_deg: -35.6415611, height_m: 11.3, yaw_deg: 59.5, pitch_deg: 1.7,
  fx_px: 747.1, fy_px: 747.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -149.012104, lat_deg: -35.6424852, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -149.0117731, lat_deg: -35.6428662, height_m: 7.7}
