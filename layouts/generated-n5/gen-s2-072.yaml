# Generated site 72 (seed 2): estuary harbour, coast facing 354 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-072
description: 'Generated site 72 (seed 2): estuary harbour, coast facing 354 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 135.8213511, lat_deg: 20.741885}
land_file: gen-s2-072_land.geojson
domain: {lon_min_deg: 135.8089573, lat_min_deg: 20.7333958, lon_max_deg: 135.8337463, lat_max_deg: 20.7503732}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 175.5
    points:
    - [135.8198288, 20.7408995]
    - [135.825662, 20.6918884]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 430.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 135.8189718, lat_deg: 20.7380342, height_m: 25.8, yaw_deg: 18.0, pitch_deg: 3.0,
  fx_px: 1547.5, fy_px: 1547.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 135.825037, lat_deg: 20.7381355, height_m: 34.5, yaw_deg: 336.5, pitch_deg: 2.3,
  fx_px: 556.2, fy_px: 556.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 135.8240664, lat_deg: 20.737956, height_m: 31.8, yaw_deg: 349.5, pitch_deg: 4.9,
  fx_px: 1168.9, fy_px: 1168.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 135.8213609, lat_deg: 20.7370015, height_m: 5.8}
- {type: lidar, name: lidar_2, lon_deg: 135.8188785, lat_deg: 20.7405903, height_m: 7.9}
