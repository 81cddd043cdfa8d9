# Generated site 72 (seed 0): estuary harbour, coast facing 107 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-072
description: 'Generated site 72 (seed 0): estuary harbour, coast facing 107 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 174.0788774, lat_deg: 14.5402464}
land_file: gen-s0-072_land.geojson
domain: {lon_min_deg: 174.0683793, lat_min_deg: 14.5325836, lon_max_deg: 174.0893762, lat_max_deg: 14.5479087}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 178.0
    points:
    - [174.0793706, 14.5395013]
    - [174.0364706, 14.5524547]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 570.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 174.0784573, lat_deg: 14.545749, height_m: 31.0, yaw_deg: 140.7, pitch_deg: 6.5,
  fx_px: 1155.5, fy_px: 1155.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 174.0775932, lat_deg: 14.5445009, height_m: 19.3, yaw_deg: 111.3, pitch_deg: 2.5,
  fx_px: 1936.3, fy_px: 1936.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 174.0752187, lat_deg: 14.5363728, height_m: 14.0, yaw_deg: 74.0, pitch_deg: 6.8,
  fx_px: 1612.8, fy_px: 1612.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 174.079457, lat_deg: 14.5404745, height_m: 6.7}
