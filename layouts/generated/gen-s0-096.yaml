# Generated site 96 (seed 0): estuary harbour, coast facing 333 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-096
description: 'Generated site 96 (seed 0): estuary harbour, coast facing 333 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -51.0875915, lat_deg: -0.5117533}
land_file: gen-s0-096_land.geojson
domain: {lon_min_deg: -51.0984555, lat_min_deg: -0.5185314, lon_max_deg: -51.0767275, lat_max_deg: -0.5049752}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 172.8
    points:
    - [-51.0882112, -0.512754]
    - [-51.0677435, -0.553369]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -51.0900528, lat_deg: -0.5153609, height_m: 30.8, yaw_deg: 342.6, pitch_deg: 3.2,
  fx_px: 1892.2, fy_px: 1892.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -51.0827124, lat_deg: -0.5118695, height_m: 19.7, yaw_deg: 341.4, pitch_deg: 6.3,
  fx_px: 604.0, fy_px: 604.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -51.0917546, lat_deg: -0.5158722, height_m: 17.3, yaw_deg: 329.6, pitch_deg: 4.5,
  fx_px: 2043.7, fy_px: 2043.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -51.0861662, lat_deg: -0.5142263, height_m: 18.1, yaw_deg: 356.4, pitch_deg: 5.0,
  fx_px: 1334.0, fy_px: 1334.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -51.0852843, lat_deg: -0.5138692, height_m: 21.1, yaw_deg: 318.3, pitch_deg: 6.4,
  fx_px: 491.8, fy_px: 491.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -51.0858478, lat_deg: -0.5141693, height_m: 14.0, yaw_deg: 349.9, pitch_deg: 6.1,
  fx_px: 524.5, fy_px: 524.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -51.0859306, lat_deg: -0.5151238, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -51.0889028, lat_deg: -0.5133404, height_m: 6.6}
