# Generated site 143 (seed 0): basin harbour, coast facing 195 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-143
description: 'Generated site 143 (seed 0): basin harbour, coast facing 195 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 178.6001164, lat_deg: 56.9584234}
land_file: gen-s0-143_land.geojson
domain: {lon_min_deg: 178.579791, lat_min_deg: 56.9513097, lon_max_deg: 178.6204494, lat_max_deg: 56.9655339}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 244.3
    points:
    - [178.601221, 56.9611108]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 178.6003168, lat_deg: 56.9621198, height_m: 31.6, yaw_deg: 174.9, pitch_deg: 6.6,
  fx_px: 1425.4, fy_px: 1425.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 178.6021518, lat_deg: 56.9622933, height_m: 33.8, yaw_deg: 222.3, pitch_deg: 2.1,
  fx_px: 2015.1, fy_px: 2015.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 178.595105, lat_deg: 56.9624727, height_m: 17.3, yaw_deg: 227.8, pitch_deg: 6.0,
  fx_px: 608.6, fy_px: 608.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 178.602893, lat_deg: 56.9594794, height_m: 4.3}
