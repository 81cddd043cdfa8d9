# Generated site 8 (seed 2): estuary harbour, coast facing 213 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-008
description: 'Generated site 8 (seed 2): estuary harbour, coast facing 213 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -145.2620593, lat_deg: -36.3836113}
land_file: gen-s2-008_land.geojson
domain: {lon_min_deg: -145.2761984, lat_min_deg: -36.3913429, lon_max_deg: -145.247923, lat_max_deg: -36.375878}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 168.9
    points:
    - [-145.2644047, -36.3802104]
    - [-145.2322363, -36.3404009]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 440.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -145.2640611, lat_deg: -36.3777447, height_m: 30.0, yaw_deg: 225.0, pitch_deg: 1.6,
  fx_px: 570.2, fy_px: 570.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -145.2533148, lat_deg: -36.3842397, height_m: 8.6, yaw_deg: 241.0, pitch_deg: 5.0,
  fx_px: 2092.5, fy_px: 2092.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -145.2547737, lat_deg: -36.3826961, height_m: 16.3, yaw_deg: 220.8, pitch_deg: 7.5,
  fx_px: 616.2, fy_px: 616.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -145.2633636, lat_deg: -36.3805132, height_m: 6.5}
- {type: lidar, name: lidar_2, lon_deg: -145.2651653, lat_deg: -36.3795607, height_m: 7.1}
