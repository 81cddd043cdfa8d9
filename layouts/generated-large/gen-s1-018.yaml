# Generated site 18 (seed 1): estuary harbour, coast facing 172 deg, 3 camera(s) and 2 LiDAR(s) (1 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-018
description: 'Generated site 18 (seed 1): estuary harbour, coast facing 172 deg, 3 camera(s) and 2 LiDAR(s) (1 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: 17.7409294, lat_deg: -25.2023022}
land_file: gen-s1-018_land.geojson
domain: {lon_min_deg: 17.7294041, lat_min_deg: -25.2110775, lon_max_deg: 17.7524531, lat_max_deg: -25.1935259}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: river mouth and channel
  rule:
    of: line
    within_m: 163.4
    points:
    - [17.7403712, -25.2041943]
    - [17.7334654, -25.1596703]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 380.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: 17.7441666, lat_deg: -25.2004152, height_m: 27.5, yaw_deg: 168.1, pitch_deg: 7.5,
  fx_px: 1360.5, fy_px: 1360.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: 17.7438655, lat_deg: -25.2003592, height_m: 27.1, yaw_deg: 143.2, pitch_deg: 6.6,
  fx_px: 1578.6, fy_px: 1578.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: 17.736548, lat_deg: -25.2013405, height_m: 22.7, yaw_deg: 185.3, pitch_deg: 4.1,
  fx_px: 1430.7, fy_px: 1430.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: 17.7394702, lat_deg: -25.2041003, height_m: 7.4}
- {type: lidar, name: lidar_2, lon_deg: 17.7412084, lat_deg: -25.2038771, height_m: 4.2}
