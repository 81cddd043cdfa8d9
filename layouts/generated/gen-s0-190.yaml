# Generated site 190 (seed 0): estuary harbour, coast facing 264 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-190
description: 'Generated site 190 (seed 0): estuary harbour, coast facing 264 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -25.5919251, lat_deg: 19.3323844}
land_file: gen-s0-190_land.geojson
domain: {lon_min_deg: -25.6020918, lat_min_deg: 19.3231469, lon_max_deg: -25.5817573, lat_max_deg: 19.3416212}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 192.0
    points:
    - [-25.5923082, 19.3347936]
    - [-25.5495865, 19.3389999]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -25.5889968, lat_deg: 19.328385, height_m: 28.6, yaw_deg: 250.0, pitch_deg: 5.1,
  fx_px: 695.3, fy_px: 695.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -25.5891133, lat_deg: 19.3272201, height_m: 12.4, yaw_deg: 248.2, pitch_deg: 6.0,
  fx_px: 592.3, fy_px: 592.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -25.590178, lat_deg: 19.3361924, height_m: 29.2, yaw_deg: 283.0, pitch_deg: 7.1,
  fx_px: 1449.4, fy_px: 1449.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -25.5922073, lat_deg: 19.335883, height_m: 5.3}
