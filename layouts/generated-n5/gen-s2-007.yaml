# Generated site 7 (seed 2): estuary harbour, coast facing 127 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-007
description: 'Generated site 7 (seed 2): estuary harbour, coast facing 127 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 92.5442612, lat_deg: 48.6620851}
land_file: gen-s2-007_land.geojson
domain: {lon_min_deg: 92.5300988, lat_min_deg: 48.6548132, lon_max_deg: 92.5584278, lat_max_deg: 48.6693553}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 184.5
    points:
    - [92.5404452, 48.6625535]
    - [92.4928534, 48.6861626]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 470.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 92.5387959, lat_deg: 48.6646829, height_m: 14.8, yaw_deg: 110.2, pitch_deg: 5.4,
  fx_px: 1392.5, fy_px: 1392.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 92.5410074, lat_deg: 48.6662208, height_m: 14.7, yaw_deg: 104.9, pitch_deg: 6.6,
  fx_px: 1456.9, fy_px: 1456.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 92.535294, lat_deg: 48.6618794, height_m: 32.1, yaw_deg: 147.2, pitch_deg: 1.5,
  fx_px: 1485.4, fy_px: 1485.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 92.5392837, lat_deg: 48.6618718, height_m: 4.6}
- {type: lidar, name: lidar_2, lon_deg: 92.53561, lat_deg: 48.6636108, height_m: 5.4}
