# Generated site 70 (seed 2): basin harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-070
description: 'Generated site 70 (seed 2): basin harbour, coast facing 178 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -167.5991674, lat_deg: 42.1841748}
land_file: gen-s2-070_land.geojson
domain: {lon_min_deg: -167.6121762, lat_min_deg: 42.1744229, lon_max_deg: -167.5861545, lat_max_deg: 42.1939253}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 338.2
    points:
    - [-167.5953268, 42.1867645]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -167.5915211, lat_deg: 42.1889319, height_m: 15.2, yaw_deg: 209.9, pitch_deg: 3.8,
  fx_px: 1947.8, fy_px: 1947.8, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -167.6046852, lat_deg: 42.1876298, height_m: 29.2, yaw_deg: 143.3, pitch_deg: 4.5,
  fx_px: 2424.3, fy_px: 2424.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -167.5916532, lat_deg: 42.1888548, height_m: 31.4, yaw_deg: 153.9, pitch_deg: 3.1,
  fx_px: 1915.0, fy_px: 1915.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -167.5927201, lat_deg: 42.1848422, height_m: 5.6}
- {type: lidar, name: lidar_2, lon_deg: -167.593803, lat_deg: 42.1847803, height_m: 5.9}
