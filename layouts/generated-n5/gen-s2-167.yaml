# Generated site 167 (seed 2): basin harbour, coast facing 69 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-167
description: 'Generated site 167 (seed 2): basin harbour, coast facing 69 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: 27.3606612, lat_deg: 6.2721118}
land_file: gen-s2-167_land.geojson
domain: {lon_min_deg: 27.3491548, lat_min_deg: 6.2639038, lon_max_deg: 27.372168, lat_max_deg: 6.2803195}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 265.4
    points:
    - [27.3597186, 6.2712019]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 530.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 27.3570049, lat_deg: 6.2777083, height_m: 14.1, yaw_deg: 62.2, pitch_deg: 4.5,
  fx_px: 1845.4, fy_px: 1845.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 27.3601079, lat_deg: 6.2688804, height_m: 17.6, yaw_deg: 45.7, pitch_deg: 6.9,
  fx_px: 1253.3, fy_px: 1253.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 27.357305, lat_deg: 6.27496, height_m: 24.6, yaw_deg: 47.1, pitch_deg: 1.3,
  fx_px: 1154.0, fy_px: 1154.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 27.3603442, lat_deg: 6.2731474, height_m: 7.0}
- {type: lidar, name: lidar_2, lon_deg: 27.3605351, lat_deg: 6.2727475, height_m: 6.5}
