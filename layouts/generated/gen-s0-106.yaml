# Generated site 106 (seed 0): estuary harbour, coast facing 288 deg, 2 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-106
description: 'Generated site 106 (seed 0): estuary harbour, coast facing 288 deg, 2 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 167.9836458, lat_deg: 37.8752562}
land_file: gen-s0-106_land.geojson
domain: {lon_min_deg: 167.9722337, lat_min_deg: 37.8656717, lon_max_deg: 167.9950609, lat_max_deg: 37.8848396}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 147.2
    points:
    - [167.9861753, 37.8729751]
    - [168.034331, 37.8603729]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 400.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 167.991039, lat_deg: 37.8782534, height_m: 22.9, yaw_deg: 298.5, pitch_deg: 5.1,
  fx_px: 1428.2, fy_px: 1428.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 167.9901035, lat_deg: 37.8752791, height_m: 15.9, yaw_deg: 258.0, pitch_deg: 1.4,
  fx_px: 1921.5, fy_px: 1921.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 167.9861657, lat_deg: 37.8722903, height_m: 5.4}
