# Generated site 73 (seed 2): estuary harbour, coast facing 263 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-073
description: 'Generated site 73 (seed 2): estuary harbour, coast facing 263 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -108.1247281, lat_deg: 46.4605282}
land_file: gen-s2-073_land.geojson
domain: {lon_min_deg: -108.1379153, lat_min_deg: 46.4521714, lon_max_deg: -108.1115368, lat_max_deg: 46.4688835}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 152.6
    points:
    - [-108.1223079, 46.4625446]
    - [-108.0674855, 46.4670074]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -108.1194064, lat_deg: 46.4597236, height_m: 24.5, yaw_deg: 231.8, pitch_deg: 4.2,
  fx_px: 1272.7, fy_px: 1272.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -108.1184956, lat_deg: 46.4577654, height_m: 17.6, yaw_deg: 246.7, pitch_deg: 5.4,
  fx_px: 2626.7, fy_px: 2626.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -108.1203654, lat_deg: 46.4662627, height_m: 34.2, yaw_deg: 294.7, pitch_deg: 2.5,
  fx_px: 703.6, fy_px: 703.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -108.1180788, lat_deg: 46.463683, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: -108.122131, lat_deg: 46.4632728, height_m: 6.5}
