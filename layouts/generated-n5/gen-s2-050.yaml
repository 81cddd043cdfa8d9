# Generated site 50 (seed 2): basin harbour, coast facing 311 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-050
description: 'Generated site 50 (seed 2): basin harbour, coast facing 311 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -19.3921752, lat_deg: -32.514243}
land_file: gen-s2-050_land.geojson
domain: {lon_min_deg: -19.4037134, lat_min_deg: -32.5233195, lon_max_deg: -19.3806394, lat_max_deg: -32.5051654}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 287.9
    points:
    - [-19.390027, -32.5144364]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 550.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -19.390779, lat_deg: -32.5174184, height_m: 33.9, yaw_deg: 283.3, pitch_deg: 5.0,
  fx_px: 710.7, fy_px: 710.7, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -19.3832963, lat_deg: -32.5097515, height_m: 25.3, yaw_deg: 325.3, pitch_deg: 3.1,
  fx_px: 1833.2, fy_px: 1833.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -19.3915923, lat_deg: -32.5183355, height_m: 33.4, yaw_deg: 295.0, pitch_deg: 6.4,
  fx_px: 2055.2, fy_px: 2055.2, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -19.3927399, lat_deg: -32.5143189, height_m: 6.8}
- {type: lidar, name: lidar_2, lon_deg: -19.392436, lat_deg: -32.5139653, height_m: 4.1}
