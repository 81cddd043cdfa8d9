# Generated site 107 (seed 0): estuary harbour, coast facing 263 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-107
description: 'Generated site 107 (seed 0): estuary harbour, coast facing 263 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 176.7435794, lat_deg: 27.6005316}
land_file: gen-s0-107_land.geojson
domain: {lon_min_deg: 176.7340736, lat_min_deg: 27.5930635, lon_max_deg: 176.7530865, lat_max_deg: 27.607999}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 203.3
    points:
    - [176.7434393, 27.5988434]
    - [176.7839937, 27.6030568]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 176.7465324, lat_deg: 27.6053593, height_m: 31.4, yaw_deg: 246.2, pitch_deg: 5.7,
  fx_px: 507.0, fy_px: 507.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 176.7464054, lat_deg: 27.6062544, height_m: 30.3, yaw_deg: 269.0, pitch_deg: 1.3,
  fx_px: 2237.4, fy_px: 2237.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 176.7435169, lat_deg: 27.600041, height_m: 5.6}
