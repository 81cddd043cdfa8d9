# Generated site 18 (seed 2): estuary harbour, coast facing 218 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-018
description: 'Generated site 18 (seed 2): estuary harbour, coast facing 218 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -60.5770915, lat_deg: 32.4772201}
land_file: gen-s2-018_land.geojson
domain: {lon_min_deg: -60.5885264, lat_min_deg: 32.4707737, lon_max_deg: -60.5656548, lat_max_deg: 32.4836655}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 173.4
    points:
    - [-60.5803644, 32.4783407]
    - [-60.5507373, 32.5101722]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 460.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -60.5763057, lat_deg: 32.4782657, height_m: 18.7, yaw_deg: 242.5, pitch_deg: 4.7,
  fx_px: 1164.6, fy_px: 1164.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -60.5741608, lat_deg: 32.4772232, height_m: 28.5, yaw_deg: 245.4, pitch_deg: 5.4,
  fx_px: 1501.9, fy_px: 1501.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -60.5718035, lat_deg: 32.4752156, height_m: 9.6, yaw_deg: 239.5, pitch_deg: 1.9,
  fx_px: 2536.9, fy_px: 2536.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -60.5793723, lat_deg: 32.4779417, height_m: 7.7}
- {type: lidar, name: lidar_2, lon_deg: -60.5789903, lat_deg: 32.4813968, height_m: 7.5}
