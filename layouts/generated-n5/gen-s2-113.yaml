# Generated site 113 (seed 2): basin harbour, coast facing 325 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-113
description: 'Generated site 113 (seed 2): basin harbour, coast facing 325 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -178.3997013, lat_deg: -23.8641119}
land_file: gen-s2-113_land.geojson
domain: {lon_min_deg: -178.4088922, lat_min_deg: -23.8735846, lon_max_deg: -178.3905119, lat_max_deg: -23.8546386}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 243.9
    points:
    - [-178.396852, -23.8642268]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 590.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -178.4025323, lat_deg: -23.8704644, height_m: 24.0, yaw_deg: 309.8, pitch_deg: 7.2,
  fx_px: 735.6, fy_px: 735.6, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -178.3929811, lat_deg: -23.8629303, height_m: 34.6, yaw_deg: 312.1, pitch_deg: 4.9,
  fx_px: 1318.4, fy_px: 1318.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -178.4040165, lat_deg: -23.8714448, height_m: 24.1, yaw_deg: 306.5, pitch_deg: 3.2,
  fx_px: 1590.6, fy_px: 1590.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -178.3988448, lat_deg: -23.8637492, height_m: 7.3}
- {type: lidar, name: lidar_2, lon_deg: -178.3985257, lat_deg: -23.8635003, height_m: 7.2}
