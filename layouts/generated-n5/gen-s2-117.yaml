# Generated site 117 (seed 2): basin harbour, coast facing 67 deg, 3 camera(s) and 2 LiDAR(s); drawn by marinabench layout generate (fictional).
name: gen-s2-117
description: 'Generated site 117 (seed 2): basin harbour, coast facing 67 deg, 3 camera(s) and 2 LiDAR(s); drawn
  by marinabench layout generate (fictional).'
anchor: {lon_deg: -163.5913686, lat_deg: 43.3164896}
land_file: gen-s2-117_land.geojson
domain: {lon_min_deg: -163.6056379, lat_min_deg: 43.3066022, lon_max_deg: -163.5770946, lat_max_deg: 43.3263752}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 310.0
    points:
    - [-163.5939343, 43.3104082]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 360.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -163.5962571, lat_deg: 43.3112788, height_m: 16.1, yaw_deg: 59.7, pitch_deg: 7.7,
  fx_px: 1303.1, fy_px: 1303.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -163.5991431, lat_deg: 43.3155647, height_m: 22.0, yaw_deg: 83.2, pitch_deg: 2.8,
  fx_px: 1216.7, fy_px: 1216.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -163.6021354, lat_deg: 43.3206882, height_m: 9.6, yaw_deg: 57.4, pitch_deg: 2.4,
  fx_px: 2414.0, fy_px: 2414.0, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -163.5931783, lat_deg: 43.3127716, height_m: 5.5}
- {type: lidar, name: lidar_2, lon_deg: -163.5927077, lat_deg: 43.3120631, height_m: 7.8}
