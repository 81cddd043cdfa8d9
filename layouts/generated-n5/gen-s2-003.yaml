# Generated site 3 (seed 2): open harbour, coast facing 211 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-003
description: 'Generated site 3 (seed 2): open harbour, coast facing 211 deg, 3 camera(s) and 2 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: 2.549244, lat_deg: 4.617878}
land_file: gen-s2-003_land.geojson
domain: {lon_min_deg: 2.5405212, lat_min_deg: 4.6113072, lon_max_deg: 2.5579669, lat_max_deg: 4.6244486}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 229.1
    points:
    - [2.5493982, 4.6186284]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 2.5487676, lat_deg: 4.6197163, height_m: 21.2, yaw_deg: 231.0, pitch_deg: 7.6,
  fx_px: 622.5, fy_px: 622.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 2.5542925, lat_deg: 4.6163189, height_m: 25.5, yaw_deg: 227.5, pitch_deg: 4.4,
  fx_px: 460.6, fy_px: 460.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 2.5542384, lat_deg: 4.6164085, height_m: 8.7, yaw_deg: 245.8, pitch_deg: 1.8,
  fx_px: 1836.2, fy_px: 1836.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 2.5525921, lat_deg: 4.6177264, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: 2.5490433, lat_deg: 4.6180391, height_m: 4.4}
