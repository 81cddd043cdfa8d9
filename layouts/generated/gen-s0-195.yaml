# Generated site 195 (seed 0): basin harbour, coast facing 114 deg, 3 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-195
description: 'Generated site 195 (seed 0): basin harbour, coast facing 114 deg, 3 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 44.1686406, lat_deg: 8.1238682}
land_file: gen-s0-195_land.geojson
domain: {lon_min_deg: 44.1598528, lat_min_deg: 8.1151722, lon_max_deg: 44.1774287, lat_max_deg: 8.1325641}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 249.3
    points:
    - [44.1689364, 8.124734]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 44.1669541, lat_deg: 8.1232609, height_m: 28.9, yaw_deg: 114.2, pitch_deg: 6.4,
  fx_px: 2451.8, fy_px: 2451.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 44.1661242, lat_deg: 8.1218793, height_m: 9.8, yaw_deg: 112.7, pitch_deg: 7.3,
  fx_px: 1878.5, fy_px: 1878.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 44.1643686, lat_deg: 8.1179753, height_m: 21.0, yaw_deg: 136.8, pitch_deg: 1.9,
  fx_px: 488.4, fy_px: 488.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 44.1708491, lat_deg: 8.1251839, height_m: 6.5}
