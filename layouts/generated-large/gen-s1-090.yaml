# Generated site 90 (seed 1): estuary harbour, coast facing 48 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-090
description: 'Generated site 90 (seed 1): estuary harbour, coast facing 48 deg, 4 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -136.9546207, lat_deg: 27.0693351}
land_file: gen-s1-090_land.geojson
domain: {lon_min_deg: -136.9672472, lat_min_deg: 27.0600995, lon_max_deg: -136.9419921, lat_max_deg: 27.0785697}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 184.6
    points:
    - [-136.9565854, 27.0708553]
    - [-136.9955879, 27.0392276]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 420.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -136.962621, lat_deg: 27.07347, height_m: 25.2, yaw_deg: 31.4, pitch_deg: 7.4,
  fx_px: 2284.5, fy_px: 2284.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -136.9626507, lat_deg: 27.0734289, height_m: 27.0, yaw_deg: 23.6, pitch_deg: 6.9,
  fx_px: 2637.6, fy_px: 2637.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -136.9536558, lat_deg: 27.0648208, height_m: 21.0, yaw_deg: 64.9, pitch_deg: 1.4,
  fx_px: 703.1, fy_px: 703.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -136.9521156, lat_deg: 27.0625782, height_m: 20.0, yaw_deg: 59.3, pitch_deg: 1.6,
  fx_px: 664.7, fy_px: 664.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -136.9559999, lat_deg: 27.069967, height_m: 4.8}
- {type: lidar, name: lidar_2, lon_deg: -136.9584678, lat_deg: 27.0678739, height_m: 5.7}
