# Generated site 189 (seed 0): basin harbour, coast facing 17 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-189
description: 'Generated site 189 (seed 0): basin harbour, coast facing 17 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 176.7222479, lat_deg: -36.3808559}
land_file: gen-s0-189_land.geojson
domain: {lon_min_deg: 176.7112424, lat_min_deg: -36.3876872, lon_max_deg: 176.7332515, lat_max_deg: -36.3740235}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 276.5
    points:
    - [176.7241252, -36.3831939]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 176.7189567, lat_deg: -36.3831105, height_m: 30.3, yaw_deg: 345.1, pitch_deg: 2.3,
  fx_px: 592.4, fy_px: 592.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 176.7153172, lat_deg: -36.3822418, height_m: 15.7, yaw_deg: 9.1, pitch_deg: 3.9,
  fx_px: 1508.8, fy_px: 1508.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 176.7237393, lat_deg: -36.3812606, height_m: 6.5}
