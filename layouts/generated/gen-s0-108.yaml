# Generated site 108 (seed 0): open harbour, coast facing 117 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-108
description: 'Generated site 108 (seed 0): open harbour, coast facing 117 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 178.2961116, lat_deg: -29.9458281}
land_file: gen-s0-108_land.geojson
domain: {lon_min_deg: 178.2849159, lat_min_deg: -29.9530919, lon_max_deg: 178.3073056, lat_max_deg: -29.9385634}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 236.9
    points:
    - [178.2935244, -29.9484898]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 410.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 178.2932889, lat_deg: -29.946051, height_m: 34.2, yaw_deg: 101.1, pitch_deg: 4.2,
  fx_px: 1339.3, fy_px: 1339.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 178.2955019, lat_deg: -29.942301, height_m: 28.5, yaw_deg: 86.6, pitch_deg: 5.2,
  fx_px: 628.3, fy_px: 628.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 178.2919827, lat_deg: -29.9496347, height_m: 17.4, yaw_deg: 104.9, pitch_deg: 7.4,
  fx_px: 1857.7, fy_px: 1857.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 178.296927, lat_deg: -29.9403462, height_m: 29.5, yaw_deg: 113.4, pitch_deg: 2.7,
  fx_px: 1666.6, fy_px: 1666.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 178.2926603, lat_deg: -29.9479533, height_m: 7.8}
