# Generated site 104 (seed 0): basin harbour, coast facing 86 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-104
description: 'Generated site 104 (seed 0): basin harbour, coast facing 86 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 85.5639904, lat_deg: -59.2294391}
land_file: gen-s0-104_land.geojson
domain: {lon_min_deg: 85.5480758, lat_min_deg: -59.2375551, lon_max_deg: 85.5798975, lat_max_deg: -59.2213213}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 310.2
    points:
    - [85.5634395, -59.2263498]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 85.5613492, lat_deg: -59.2319715, height_m: 18.3, yaw_deg: 58.5, pitch_deg: 7.3,
  fx_px: 1821.7, fy_px: 1821.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 85.5613758, lat_deg: -59.2323023, height_m: 10.9, yaw_deg: 92.6, pitch_deg: 2.4,
  fx_px: 1587.4, fy_px: 1587.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 85.5663841, lat_deg: -59.224832, height_m: 5.2}
