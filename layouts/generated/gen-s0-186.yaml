# Generated site 186 (seed 0): estuary harbour, coast facing 236 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-186
description: 'Generated site 186 (seed 0): estuary harbour, coast facing 236 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 141.2088647, lat_deg: 7.6522428}
land_file: gen-s0-186_land.geojson
domain: {lon_min_deg: 141.1976314, lat_min_deg: 7.6434864, lon_max_deg: 141.2200985, lat_max_deg: 7.660999}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 167.2
    points:
    - [141.2072078, 7.6554538]
    - [141.2462169, 7.6820198]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 560.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 141.2139732, lat_deg: 7.6496602, height_m: 18.9, yaw_deg: 205.3, pitch_deg: 5.0,
  fx_px: 2328.9, fy_px: 2328.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 141.2108289, lat_deg: 7.6536608, height_m: 33.4, yaw_deg: 233.7, pitch_deg: 5.3,
  fx_px: 1773.0, fy_px: 1773.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 141.2108059, lat_deg: 7.653798, height_m: 28.3, yaw_deg: 263.8, pitch_deg: 5.6,
  fx_px: 737.7, fy_px: 737.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 141.2136763, lat_deg: 7.6498919, height_m: 11.7, yaw_deg: 218.5, pitch_deg: 7.1,
  fx_px: 1180.9, fy_px: 1180.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 141.2078646, lat_deg: 7.6548628, height_m: 7.6}
