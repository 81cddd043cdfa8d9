# Generated site 67 (seed 0): open harbour, coast facing 259 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-067
description: 'Generated site 67 (seed 0): open harbour, coast facing 259 deg, 4 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 119.4383831, lat_deg: -6.6456005}
land_file: gen-s0-067_land.geojson
domain: {lon_min_deg: 119.4274368, lat_min_deg: -6.6546867, lon_max_deg: 119.449329, lat_max_deg: -6.6365141}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 264.7
    points:
    - [119.4403839, -6.6447418]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 540.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 119.4414857, lat_deg: -6.6439812, height_m: 30.9, yaw_deg: 227.3, pitch_deg: 4.4,
  fx_px: 1149.1, fy_px: 1149.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 119.4408506, lat_deg: -6.6407897, height_m: 9.9, yaw_deg: 291.5, pitch_deg: 5.1,
  fx_px: 535.5, fy_px: 535.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 119.4422847, lat_deg: -6.6499401, height_m: 31.5, yaw_deg: 254.4, pitch_deg: 7.6,
  fx_px: 536.4, fy_px: 536.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 119.4423961, lat_deg: -6.6513306, height_m: 19.3, yaw_deg: 237.4, pitch_deg: 2.2,
  fx_px: 1974.1, fy_px: 1974.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 119.4393908, lat_deg: -6.6449286, height_m: 7.3}
