# Generated site 164 (seed 0): estuary harbour, coast facing 307 deg, 4 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-164
description: 'Generated site 164 (seed 0): estuary harbour, coast facing 307 deg, 4 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -54.969523, lat_deg: -2.6121594}
land_file: gen-s0-164_land.geojson
domain: {lon_min_deg: -54.9811284, lat_min_deg: -2.6186237, lon_max_deg: -54.9579178, lat_max_deg: -2.605695}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 176.9
    points:
    - [-54.9720489, -2.6134879]
    - [-54.9328378, -2.6428315]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -54.9659527, lat_deg: -2.6103838, height_m: 17.0, yaw_deg: 280.7, pitch_deg: 4.8,
  fx_px: 2062.1, fy_px: 2062.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -54.9705391, lat_deg: -2.6161881, height_m: 30.8, yaw_deg: 321.6, pitch_deg: 4.5,
  fx_px: 535.6, fy_px: 535.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -54.9682339, lat_deg: -2.6133181, height_m: 20.6, yaw_deg: 290.0, pitch_deg: 4.1,
  fx_px: 1547.6, fy_px: 1547.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -54.96879, lat_deg: -2.6137756, height_m: 32.1, yaw_deg: 304.3, pitch_deg: 7.1,
  fx_px: 596.5, fy_px: 596.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -54.9683971, lat_deg: -2.6149598, height_m: 6.9}
- {type: lidar, name: lidar_2, lon_deg: -54.971335, lat_deg: -2.6128716, height_m: 6.2}
