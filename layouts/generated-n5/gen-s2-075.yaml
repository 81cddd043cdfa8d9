# Generated site 75 (seed 2): basin harbour, coast facing 117 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-075
description: 'Generated site 75 (seed 2): basin harbour, coast facing 117 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -17.410599, lat_deg: -15.9037934}
land_file: gen-s2-075_land.geojson
domain: {lon_min_deg: -17.4195694, lat_min_deg: -15.9130766, lon_max_deg: -17.4016294, lat_max_deg: -15.8945099}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 325.4
    points:
    - [-17.4147471, -15.905451]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -17.4158255, lat_deg: -15.9043673, height_m: 32.3, yaw_deg: 102.5, pitch_deg: 7.9,
  fx_px: 1887.8, fy_px: 1887.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -17.414138, lat_deg: -15.9005521, height_m: 18.6, yaw_deg: 84.1, pitch_deg: 5.6,
  fx_px: 1329.2, fy_px: 1329.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -17.4130632, lat_deg: -15.8987078, height_m: 27.6, yaw_deg: 125.6, pitch_deg: 4.0,
  fx_px: 732.7, fy_px: 732.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -17.4122914, lat_deg: -15.9044116, height_m: 5.4}
- {type: lidar, name: lidar_2, lon_deg: -17.4126224, lat_deg: -15.9051329, height_m: 5.1}
