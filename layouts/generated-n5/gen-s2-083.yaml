# Generated site 83 (seed 2): estuary harbour, coast facing 165 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-083
description: 'Generated site 83 (seed 2): estuary harbour, coast facing 165 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 15.5454829, lat_deg: 24.7132038}
land_file: gen-s2-083_land.geojson
domain: {lon_min_deg: 15.5346404, lat_min_deg: 24.7059486, lon_max_deg: 15.5563266, lat_max_deg: 24.7204582}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 140.2
    points:
    - [15.5429734, 24.7134228]
    - [15.5313662, 24.7532307]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 390.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 15.5463174, lat_deg: 24.7162131, height_m: 19.5, yaw_deg: 177.2, pitch_deg: 1.6,
  fx_px: 2446.5, fy_px: 2446.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 15.550552, lat_deg: 24.7173123, height_m: 26.2, yaw_deg: 148.8, pitch_deg: 8.0,
  fx_px: 634.6, fy_px: 634.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 15.5417496, lat_deg: 24.7147188, height_m: 14.9, yaw_deg: 133.5, pitch_deg: 3.8,
  fx_px: 1363.3, fy_px: 1363.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 15.5414297, lat_deg: 24.7160799, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 15.5422793, lat_deg: 24.7134688, height_m: 6.5}
