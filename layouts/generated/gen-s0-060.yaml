# Generated site 60 (seed 0): open harbour, coast facing 188 deg, 6 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-060
description: 'Generated site 60 (seed 0): open harbour, coast facing 188 deg, 6 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 160.2074787, lat_deg: 20.0409365}
land_file: gen-s0-060_land.geojson
domain: {lon_min_deg: 160.1987767, lat_min_deg: 20.0320034, lon_max_deg: 160.2161816, lat_max_deg: 20.0498692}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 205.0
    points:
    - [160.2067675, 20.0443505]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 500.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 160.2063485, lat_deg: 20.0450094, height_m: 14.9, yaw_deg: 190.8, pitch_deg: 5.3,
  fx_px: 2285.6, fy_px: 2285.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 160.2079512, lat_deg: 20.0448738, height_m: 15.5, yaw_deg: 176.9, pitch_deg: 5.7,
  fx_px: 1804.5, fy_px: 1804.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 160.2076406, lat_deg: 20.0449617, height_m: 11.0, yaw_deg: 213.9, pitch_deg: 6.8,
  fx_px: 486.4, fy_px: 486.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 160.2033868, lat_deg: 20.0452056, height_m: 31.4, yaw_deg: 181.9, pitch_deg: 1.9,
  fx_px: 1569.0, fy_px: 1569.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 160.2143043, lat_deg: 20.0442799, height_m: 24.8, yaw_deg: 201.9, pitch_deg: 4.4,
  fx_px: 1298.2, fy_px: 1298.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 160.2100926, lat_deg: 20.0450592, height_m: 18.2, yaw_deg: 185.7, pitch_deg: 1.1,
  fx_px: 1677.8, fy_px: 1677.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 160.2066995, lat_deg: 20.0438848, height_m: 5.7}
- {type: lidar, name: lidar_2, lon_deg: 160.2074206, lat_deg: 20.0448585, height_m: 5.3}
