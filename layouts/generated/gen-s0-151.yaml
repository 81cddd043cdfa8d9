# Generated site 151 (seed 0): estuary harbour, coast facing 149 deg, 5 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-151
description: 'Generated site 151 (seed 0): estuary harbour, coast facing 149 deg, 5 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 77.3603421, lat_deg: -18.2008036}
land_file: gen-s0-151_land.geojson
domain: {lon_min_deg: 77.3509464, lat_min_deg: -18.2097991, lon_max_deg: 77.3697368, lat_max_deg: -18.1918076}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 190.1
    points:
    - [77.3649495, -18.200331]
    - [77.3441811, -18.1670149]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 77.3651885, lat_deg: -18.1963477, height_m: 14.9, yaw_deg: 131.7, pitch_deg: 7.8,
  fx_px: 602.7, fy_px: 602.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 77.3665591, lat_deg: -18.1958171, height_m: 23.8, yaw_deg: 142.0, pitch_deg: 4.1,
  fx_px: 606.8, fy_px: 606.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 77.3554372, lat_deg: -18.2019338, height_m: 24.9, yaw_deg: 118.3, pitch_deg: 5.1,
  fx_px: 747.0, fy_px: 747.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 77.3661053, lat_deg: -18.1960013, height_m: 14.3, yaw_deg: 122.9, pitch_deg: 7.5,
  fx_px: 2008.6, fy_px: 2008.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 77.3577923, lat_deg: -18.1999667, height_m: 32.3, yaw_deg: 126.8, pitch_deg: 4.4,
  fx_px: 461.5, fy_px: 461.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 77.3638999, lat_deg: -18.2006868, height_m: 6.4}
