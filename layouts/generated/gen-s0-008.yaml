# Generated site 8 (seed 0): basin harbour, coast facing 193 deg, 6 camera(s) and 1 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s0-008
description: 'Generated site 8 (seed 0): basin harbour, coast facing 193 deg, 6 camera(s) and 1 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 99.3231654, lat_deg: -41.921535}
land_file: gen-s0-008_land.geojson
domain: {lon_min_deg: 99.3119408, lat_min_deg: -41.9295661, lon_max_deg: 99.3343872, lat_max_deg: -41.9135027}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 299.4
    points:
    - [99.3230564, -41.920395]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 350.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 99.3304773, lat_deg: -41.9208411, height_m: 17.0, yaw_deg: 190.4, pitch_deg: 2.0,
  fx_px: 1202.1, fy_px: 1202.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 99.3289288, lat_deg: -41.9206815, height_m: 19.9, yaw_deg: 186.5, pitch_deg: 4.8,
  fx_px: 2011.6, fy_px: 2011.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 99.3224595, lat_deg: -41.9190143, height_m: 15.3, yaw_deg: 196.8, pitch_deg: 2.0,
  fx_px: 1651.5, fy_px: 1651.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: 99.3311321, lat_deg: -41.9208818, height_m: 25.7, yaw_deg: 164.4, pitch_deg: 4.2,
  fx_px: 514.4, fy_px: 514.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: 99.3168398, lat_deg: -41.9180361, height_m: 24.3, yaw_deg: 188.8, pitch_deg: 5.0,
  fx_px: 618.7, fy_px: 618.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: 99.3192199, lat_deg: -41.9184903, height_m: 28.2, yaw_deg: 189.4, pitch_deg: 2.4,
  fx_px: 656.4, fy_px: 656.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 99.3242639, lat_deg: -41.9222548, height_m: 7.7}
