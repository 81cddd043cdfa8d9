# Generated site 155 (seed 0): basin harbour, coast facing 214 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-155
description: 'Generated site 155 (seed 0): basin harbour, coast facing 214 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -74.4237155, lat_deg: -25.1936403}
land_file: gen-s0-155_land.geojson
domain: {lon_min_deg: -74.4362074, lat_min_deg: -25.201489, lon_max_deg: -74.4112251, lat_max_deg: -25.1857906}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 296.7
    points:
    - [-74.4211581, -25.1913775]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -74.415289, lat_deg: -25.1927997, height_m: 13.6, yaw_deg: 234.6, pitch_deg: 6.7,
  fx_px: 1702.1, fy_px: 1702.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -74.4199288, lat_deg: -25.1907326, height_m: 29.0, yaw_deg: 244.6, pitch_deg: 7.1,
  fx_px: 551.6, fy_px: 551.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -74.4194554, lat_deg: -25.1909207, height_m: 24.0, yaw_deg: 201.4, pitch_deg: 3.8,
  fx_px: 459.2, fy_px: 459.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -74.4202949, lat_deg: -25.1935513, height_m: 4.4}
