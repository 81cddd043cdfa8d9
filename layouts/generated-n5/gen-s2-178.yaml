# Generated site 178 (seed 2): estuary harbour, coast facing 28 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-178
description: 'Generated site 178 (seed 2): estuary harbour, coast facing 28 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -94.9813303, lat_deg: -5.4638625}
land_file: gen-s2-178_land.geojson
domain: {lon_min_deg: -94.9896136, lat_min_deg: -5.4721411, lon_max_deg: -94.9730472, lat_max_deg: -5.4555839}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 149.3
    points:
    - [-94.9844726, -5.4614297]
    - [-95.0008521, -5.492083]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -94.9871972, lat_deg: -5.4624404, height_m: 18.5, yaw_deg: 42.6, pitch_deg: 5.2,
  fx_px: 1987.5, fy_px: 1987.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -94.9863249, lat_deg: -5.4627096, height_m: 19.8, yaw_deg: 32.6, pitch_deg: 7.5,
  fx_px: 1772.0, fy_px: 1772.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -94.9765261, lat_deg: -5.4677714, height_m: 12.7, yaw_deg: 18.0, pitch_deg: 7.6,
  fx_px: 661.4, fy_px: 661.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -94.9839569, lat_deg: -5.4619423, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -94.9851795, lat_deg: -5.4643684, height_m: 7.9}
