# Generated site 16 (seed 0): basin harbour, coast facing 65 deg, 5 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-016
description: 'Generated site 16 (seed 0): basin harbour, coast facing 65 deg, 5 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 25.8674502, lat_deg: 26.4327801}
land_file: gen-s0-016_land.geojson
domain: {lon_min_deg: 25.8546916, lat_min_deg: 26.4257991, lon_max_deg: 25.8802103, lat_max_deg: 26.43976}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 306.6
    points:
    - [25.8637161, 26.4302678]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 450.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 25.8618723, lat_deg: 26.4322442, height_m: 33.6, yaw_deg: 98.0, pitch_deg: 7.2,
  fx_px: 507.0, fy_px: 507.0, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 25.8613409, lat_deg: 26.4332757, height_m: 33.0, yaw_deg: 98.4, pitch_deg: 3.3,
  fx_px: 2144.8, fy_px: 2144.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 25.8634754, lat_deg: 26.4265484, height_m: 34.1, yaw_deg: 82.2, pitch_deg: 5.4,
  fx_px: 518.5, fy_px: 518.5, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 25.8633621, lat_deg: 26.4269249, height_m: 21.4, yaw_deg: 54.5, pitch_deg: 3.3,
  fx_px: 762.3, fy_px: 762.3, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 25.8624587, lat_deg: 26.4293699, height_m: 17.4, yaw_deg: 41.5, pitch_deg: 7.7,
  fx_px: 2589.7, fy_px: 2589.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 25.8643652, lat_deg: 26.4326096, height_m: 7.5}
- {type: lidar, name: lidar_2, lon_deg: 25.8646331, lat_deg: 26.4321682, height_m: 7.5}
