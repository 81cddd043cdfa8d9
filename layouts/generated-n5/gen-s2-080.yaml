# Generated site 80 (seed 2): estuary harbour, coast facing 208 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-080
description: 'Generated site 80 (seed 2): estuary harbour, coast facing 208 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -174.6104657, lat_deg: 48.2702795}
land_file: gen-s2-080_land.geojson
domain: {lon_min_deg: -174.6262463, lat_min_deg: 48.2629489, lon_max_deg: -174.5946806, lat_max_deg: 48.2776079}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 145.2
    points:
    - [-174.6073631, 48.27055]
    - [-174.575584, 48.3099356]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -174.6007349, lat_deg: 48.2710927, height_m: 14.0, yaw_deg: 212.5, pitch_deg: 2.3,
  fx_px: 650.0, fy_px: 650.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -174.614188, lat_deg: 48.2755933, height_m: 17.8, yaw_deg: 217.4, pitch_deg: 6.5,
  fx_px: 1436.9, fy_px: 1436.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -174.6065834, lat_deg: 48.2731546, height_m: 8.5, yaw_deg: 203.6, pitch_deg: 6.0,
  fx_px: 705.8, fy_px: 705.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -174.6063708, lat_deg: 48.2704284, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -174.6055207, lat_deg: 48.2743563, height_m: 6.8}
