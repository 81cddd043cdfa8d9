# Generated site 34 (seed 2): basin harbour, coast facing 356 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-034
description: 'Generated site 34 (seed 2): basin harbour, coast facing 356 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -30.7479333, lat_deg: 1.8183483}
land_file: gen-s2-034_land.geojson
domain: {lon_min_deg: -30.7568556, lat_min_deg: 1.8102661, lon_max_deg: -30.7390109, lat_max_deg: 1.8264303}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 298.7
    points:
    - [-30.749341, 1.8169882]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 490.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -30.7505165, lat_deg: 1.8149003, height_m: 30.4, yaw_deg: 10.3, pitch_deg: 3.4,
  fx_px: 1316.1, fy_px: 1316.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -30.7498363, lat_deg: 1.8152975, height_m: 20.6, yaw_deg: 332.3, pitch_deg: 6.1,
  fx_px: 2238.1, fy_px: 2238.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -30.7482899, lat_deg: 1.8156913, height_m: 20.5, yaw_deg: 22.8, pitch_deg: 5.5,
  fx_px: 1966.4, fy_px: 1966.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -30.7511027, lat_deg: 1.8185806, height_m: 4.9}
- {type: lidar, name: lidar_2, lon_deg: -30.7503483, lat_deg: 1.8186759, height_m: 7.7}
