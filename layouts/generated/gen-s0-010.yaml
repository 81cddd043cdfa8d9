# Generated site 10 (seed 0): basin harbour, coast facing 8 deg, 4 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-010
description: 'Generated site 10 (seed 0): basin harbour, coast facing 8 deg, 4 camera(s) and 1 LiDAR(s); drawn by
  marinabench layout generate (fictional).'
anchor: {lon_deg: -106.0796981, lat_deg: 14.0624931}
land_file: gen-s0-010_land.geojson
domain: {lon_min_deg: -106.0892249, lat_min_deg: 14.0539494, lon_max_deg: -106.0701706, lat_max_deg: 14.0710364}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 310.0
    points:
    - [-106.0803709, 14.0609972]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -106.0831592, lat_deg: 14.0588759, height_m: 20.2, yaw_deg: 349.0, pitch_deg: 2.8,
  fx_px: 624.4, fy_px: 624.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -106.0826088, lat_deg: 14.0588588, height_m: 18.9, yaw_deg: 340.0, pitch_deg: 5.0,
  fx_px: 2322.2, fy_px: 2322.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -106.0811479, lat_deg: 14.0591276, height_m: 13.9, yaw_deg: 352.7, pitch_deg: 4.0,
  fx_px: 2590.7, fy_px: 2590.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -106.077051, lat_deg: 14.0584681, height_m: 32.6, yaw_deg: 355.5, pitch_deg: 2.4,
  fx_px: 2134.5, fy_px: 2134.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -106.0817858, lat_deg: 14.0630713, height_m: 5.5}
