# Generated site 16 (seed 2): basin harbour, coast facing 276 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-016
description: 'Generated site 16 (seed 2): basin harbour, coast facing 276 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 84.64746, lat_deg: -4.7066426}
land_file: gen-s2-016_land.geojson
domain: {lon_min_deg: 84.6378092, lat_min_deg: -4.7133783, lon_max_deg: 84.6571107, lat_max_deg: -4.6999068}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 236.0
    points:
    - [84.6474433, -4.7077102]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 84.6483739, lat_deg: -4.7101231, height_m: 32.0, yaw_deg: 259.2, pitch_deg: 1.3,
  fx_px: 2219.0, fy_px: 2219.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 84.6492353, lat_deg: -4.704289, height_m: 14.3, yaw_deg: 243.8, pitch_deg: 7.6,
  fx_px: 456.8, fy_px: 456.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 84.6492507, lat_deg: -4.7047847, height_m: 17.8, yaw_deg: 247.3, pitch_deg: 7.6,
  fx_px: 553.2, fy_px: 553.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 84.6460567, lat_deg: -4.7088553, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: 84.6460723, lat_deg: -4.7083773, height_m: 5.4}
