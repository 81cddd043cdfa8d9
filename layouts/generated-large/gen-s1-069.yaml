# Generated site 69 (seed 1): basin harbour, coast facing 67 deg, 9 camera(s) and 3 LiDAR(s) (2 cluster(s) of similar sensors); drawn by marinabench layout generate (fictional).
name: gen-s1-069
description: 'Generated site 69 (seed 1): basin harbour, coast facing 67 deg, 9 camera(s) and 3 LiDAR(s) (2 cluster(s)
  of similar sensors); drawn by marinabench layout generate (fictional).'
anchor: {lon_deg: -101.7177914, lat_deg: 38.9429344}
land_file: gen-s1-069_land.geojson
domain: {lon_min_deg: -101.7302021, lat_min_deg: 38.9361463, lon_max_deg: -101.7053784, lat_max_deg: 38.9497211}
raster_cell_m: 5.0
vessel: {length_m: 5.0, beam_m: 1.0}
zones:
- id: 1
  name: basin and entrance
  rule:
    of: points
    within_m: 325.5
    points:
    - [-101.718483, 38.9425671]
- id: 2
  name: approach
  rule: {of: zone, zone: 1, within_m: 510.0}
- id: 3
  name: offshore
  rule: {of: rest}
sensors:
- {type: camera, name: cam_1, lon_deg: -101.7207668, lat_deg: 38.9420504, height_m: 24.0, yaw_deg: 64.1, pitch_deg: 6.2,
  fx_px: 745.8, fy_px: 745.8, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_2, lon_deg: -101.7210039, lat_deg: 38.942018, height_m: 24.2, yaw_deg: 76.7, pitch_deg: 7.2,
  fx_px: 1188.6, fy_px: 1188.6, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_3, lon_deg: -101.7207078, lat_deg: 38.942154, height_m: 24.5, yaw_deg: 88.4, pitch_deg: 5.6,
  fx_px: 755.2, fy_px: 755.2, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_4, lon_deg: -101.7178847, lat_deg: 38.9378992, height_m: 28.4, yaw_deg: 101.4, pitch_deg: 7.4,
  fx_px: 1245.1, fy_px: 1245.1, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_5, lon_deg: -101.7210135, lat_deg: 38.9428568, height_m: 22.4, yaw_deg: 33.1, pitch_deg: 6.6,
  fx_px: 1913.5, fy_px: 1913.5, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_6, lon_deg: -101.72212, lat_deg: 38.9459234, height_m: 29.2, yaw_deg: 76.8, pitch_deg: 7.3,
  fx_px: 1584.4, fy_px: 1584.4, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_7, lon_deg: -101.7209427, lat_deg: 38.9433534, height_m: 10.0, yaw_deg: 98.4, pitch_deg: 6.2,
  fx_px: 1794.3, fy_px: 1794.3, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: camera, name: cam_8, lon_deg: -101.7226262, lat_deg: 38.9462498, height_m: 28.9, yaw_deg: 62.6, pitch_deg: 2.1,
  fx_px: 661.9, fy_px: 661.9, cx_px: 640.0, cy_px: 360.0, width_px: 1280, height_px: 720, min_length_px: 6.0}
- {type: camera, name: cam_9, lon_deg: -101.7202855, lat_deg: 38.9415125, height_m: 8.5, yaw_deg: 57.8, pitch_deg: 7.9,
  fx_px: 1562.7, fy_px: 1562.7, cx_px: 960.0, cy_px: 540.0, width_px: 1920, height_px: 1080, min_length_px: 6.0}
- {type: lidar, name: lidar_1, lon_deg: -101.7168149, lat_deg: 38.9444696, height_m: 4.2}
- {type: lidar, name: lidar_2, lon_deg: -101.717134, lat_deg: 38.9449636, height_m: 6.9}
- {type: lidar, name: lidar_3, lon_deg: -101.7172662, lat_deg: 38.9450156, height_m: 6.7}
