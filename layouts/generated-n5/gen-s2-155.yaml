# Generated site 155 (seed 2): estuary harbour, coast facing 268 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-155
description: 'Generated site 155 (seed 2): estuary harbour, coast facing 268 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 105.853534, lat_deg: -6.0375307}
land_file: gen-s2-155_land.geojson
domain: {lon_min_deg: 105.84531, lat_min_deg: -6.0463263, lon_max_deg: 105.8617576, lat_max_deg: -6.0287349}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 165.0
    points:
    - [105.854337, -6.0409594]
    - [105.8910868, -6.0395957]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 105.8552119, lat_deg: -6.036337, height_m: 23.1, yaw_deg: 241.0, pitch_deg: 6.6,
  fx_px: 1490.4, fy_px: 1490.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 105.8554156, lat_deg: -6.0366654, height_m: 20.9, yaw_deg: 251.9, pitch_deg: 6.1,
  fx_px: 2595.4, fy_px: 2595.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 105.8562388, lat_deg: -6.0398641, height_m: 11.1, yaw_deg: 291.1, pitch_deg: 4.0,
  fx_px: 672.2, fy_px: 672.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 105.8545136, lat_deg: -6.0401128, height_m: 6.4}
- {type: lidar, name: lidar_2, lon_deg: 105.8545756, lat_deg: -6.0417907, height_m: 7.7}
