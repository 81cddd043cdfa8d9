# Generated site 129 (seed 0): estuary harbour, coast facing 34 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-129
description: 'Generated site 129 (seed 0): estuary harbour, coast facing 34 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 101.1910255, lat_deg: 44.7020048}
land_file: gen-s0-129_land.geojson
domain: {lon_min_deg: 101.1783978, lat_min_deg: 44.6936252, lon_max_deg: 101.2036569, lat_max_deg: 44.710383}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 198.4
    points:
    - [101.1874902, 44.7020148]
    - [101.1569457, 44.6699017]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 101.1839406, lat_deg: 44.7004072, height_m: 19.9, yaw_deg: 24.7, pitch_deg: 1.5,
  fx_px: 1438.5, fy_px: 1438.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 101.1794206, lat_deg: 44.7017394, height_m: 24.8, yaw_deg: 359.4, pitch_deg: 6.3,
  fx_px: 558.7, fy_px: 558.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 101.190494, lat_deg: 44.6969974, height_m: 30.0, yaw_deg: 19.8, pitch_deg: 4.9,
  fx_px: 2403.2, fy_px: 2403.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 101.1809547, lat_deg: 44.7010768, height_m: 31.5, yaw_deg: 22.0, pitch_deg: 2.4,
  fx_px: 1910.2, fy_px: 1910.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 101.1856314, lat_deg: 44.6979248, height_m: 7.7}
