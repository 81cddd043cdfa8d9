# Generated site 49 (seed 2): open harbour, coast facing 288 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-049
description: 'Generated site 49 (seed 2): open harbour, coast facing 288 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -75.7499831, lat_deg: -37.8152933}
land_file: gen-s2-049_land.geojson
domain: {lon_min_deg: -75.7613319, lat_min_deg: -37.8216096, lon_max_deg: -75.7386362, lat_max_deg: -37.8089759}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: pier and landing
  rule:
    of: points
    within_m: 271.3
    points:
    - [-75.7470023, -37.8176852]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 480.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -75.7456835, lat_deg: -37.8186673, height_m: 28.4, yaw_deg: 287.4, pitch_deg: 4.9,
  fx_px: 1583.9, fy_px: 1583.9, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -75.7456833, lat_deg: -37.818218, height_m: 29.0, yaw_deg: 292.0, pitch_deg: 4.0,
  fx_px: 571.1, fy_px: 571.1, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -75.7447384, lat_deg: -37.815171, height_m: 14.1, yaw_deg: 268.5, pitch_deg: 5.3,
  fx_px: 724.4, fy_px: 724.4, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -75.7458003, lat_deg: -37.8185699, height_m: 6.0}
- {type: lidar, name: lidar_2, lon_deg: -75.7482781, lat_deg: -37.8173505, height_m: 6.2}
