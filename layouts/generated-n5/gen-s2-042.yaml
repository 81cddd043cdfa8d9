# Generated site 42 (seed 2): estuary harbour, coast facing 342 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-042
description: 'Generated site 42 (seed 2): estuary harbour, coast facing 342 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -111.840605, lat_deg: -24.9617621}
land_file: gen-s2-042_land.geojson
domain: {lon_min_deg: -111.8522759, lat_min_deg: -24.9684564, lon_max_deg: -111.8289353, lat_max_deg: -24.9550668}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 198.7
    points:
    - [-111.8372292, -24.9606852]
    - [-111.8219656, -25.0027138]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -111.8390377, lat_deg: -24.9625461, height_m: 14.3, yaw_deg: 309.8, pitch_deg: 1.1,
  fx_px: 1217.0, fy_px: 1217.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -111.8450024, lat_deg: -24.9647482, height_m: 29.5, yaw_deg: 333.2, pitch_deg: 4.8,
  fx_px: 620.3, fy_px: 620.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -111.8418486, lat_deg: -24.9636258, height_m: 15.8, yaw_deg: 335.7, pitch_deg: 4.2,
  fx_px: 747.2, fy_px: 747.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -111.8349139, lat_deg: -24.9632209, height_m: 6.2}
- {type: lidar, name: lidar_2, lon_deg: -111.8383474, lat_deg: -24.9612413, height_m: 6.8}
