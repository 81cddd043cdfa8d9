# Generated site 189 (seed 2): estuary harbour, coast facing 203 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-189
description: 'Generated site 189 (seed 2): estuary harbour, coast facing 203 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -163.9717089, lat_deg: 8.8953874}
land_file: gen-s2-189_land.geojson
domain: {lon_min_deg: -163.9831007, lat_min_deg: 8.8863694, lon_max_deg: -163.9603165, lat_max_deg: 8.9044051}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 204.3
    points:
    - [-163.9744728, 8.8953253]
    - [-163.955486, 8.9398181]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -163.9766328, lat_deg: 8.8997673, height_m: 8.1, yaw_deg: 171.2, pitch_deg: 3.8,
  fx_px: 594.2, fy_px: 594.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -163.96501, lat_deg: 8.8947314, height_m: 9.7, yaw_deg: 172.5, pitch_deg: 6.9,
  fx_px: 1317.9, fy_px: 1317.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -163.9649165, lat_deg: 8.8947064, height_m: 30.0, yaw_deg: 208.2, pitch_deg: 1.8,
  fx_px: 478.8, fy_px: 478.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -163.9739211, lat_deg: 8.8998427, height_m: 7.2}
- {type: lidar, name: lidar_2, lon_deg: -163.9732987, lat_deg: 8.8950558, height_m: 7.0}
