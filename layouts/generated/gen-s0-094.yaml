# Generated site 94 (seed 0): basin harbour, coast facing 147 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-094
description: 'Generated site 94 (seed 0): basin harbour, coast facing 147 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -74.9317814, lat_deg: -14.7654936}
land_file: gen-s0-094_land.geojson
domain: {lon_min_deg: -74.9434754, lat_min_deg: -14.7721398, lon_max_deg: -74.9200881, lat_max_deg: -14.7588467}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 293.7
    points:
    - [-74.9315224, -14.7628573]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -74.9317226, lat_deg: -14.7612538, height_m: 14.9, yaw_deg: 171.3, pitch_deg: 1.3,
  fx_px: 512.1, fy_px: 512.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -74.9292857, lat_deg: -14.7594162, height_m: 9.5, yaw_deg: 164.0, pitch_deg: 6.9,
  fx_px: 483.8, fy_px: 483.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -74.9290499, lat_deg: -14.7591461, height_m: 9.8, yaw_deg: 179.8, pitch_deg: 4.4,
  fx_px: 690.6, fy_px: 690.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -74.929181, lat_deg: -14.7629245, height_m: 6.6}
