# Generated site 32 (seed 0): estuary harbour, coast facing 191 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-032
description: 'Generated site 32 (seed 0): estuary harbour, coast facing 191 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 162.4935835, lat_deg: 56.8539008}
land_file: gen-s0-032_land.geojson
domain: {lon_min_deg: 162.4725621, lat_min_deg: 56.8444769, lon_max_deg: 162.5146155, lat_max_deg: 56.8633211}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 198.6
    points:
    - [162.4940474, 56.8552125]
    - [162.5117388, 56.9036137]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 162.4844157, lat_deg: 56.8597053, height_m: 32.9, yaw_deg: 157.3, pitch_deg: 5.4,
  fx_px: 463.9, fy_px: 463.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 162.5068682, lat_deg: 56.8571327, height_m: 22.3, yaw_deg: 222.4, pitch_deg: 5.1,
  fx_px: 689.2, fy_px: 689.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 162.4961283, lat_deg: 56.8551952, height_m: 6.1}
