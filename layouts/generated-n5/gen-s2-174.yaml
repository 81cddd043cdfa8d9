# Generated site 174 (seed 2): estuary harbour, coast facing 11 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-174
description: 'Generated site 174 (seed 2): estuary harbour, coast facing 11 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 43.4201453, lat_deg: -32.4823331}
land_file: gen-s2-174_land.geojson
domain: {lon_min_deg: 43.406445, lat_min_deg: -32.492219, lon_max_deg: 43.4338425, lat_max_deg: -32.4724457}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 181.4
    points:
    - [43.4228788, -32.4848493]
    - [43.4123836, -32.5323706]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 43.41539, lat_deg: -32.4861657, height_m: 10.1, yaw_deg: 338.5, pitch_deg: 2.6,
  fx_px: 738.9, fy_px: 738.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 43.417893, lat_deg: -32.4868544, height_m: 21.4, yaw_deg: 20.4, pitch_deg: 3.9,
  fx_px: 750.5, fy_px: 750.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 43.4183767, lat_deg: -32.4867601, height_m: 8.5, yaw_deg: 44.5, pitch_deg: 7.2,
  fx_px: 650.1, fy_px: 650.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 43.4233902, lat_deg: -32.4882417, height_m: 5.0}
- {type: lidar, name: lidar_2, lon_deg: 43.4239579, lat_deg: -32.4852314, height_m: 4.4}
